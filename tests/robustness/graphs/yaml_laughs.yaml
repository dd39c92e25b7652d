cellmap: 1
description: >-
  The "billion laughs": nine anchors, each a list of nine aliases to the one before, expand to 9^9 (387 million)
  YAML nodes from 700 bytes. yaml-cpp shares the aliased nodes, so it loads; every walk over the graph then visits
  the whole expansion (validate and run spun at full CPU until killed).
params:
  a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]
  b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
  c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
  d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
  e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
  f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
  g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
  h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
  i: [*h, *h, *h, *h, *h, *h, *h, *h, *h]
nodes:
  - id: read
    type: io.read_cloud
    params: {path: ../../data/cube.xyz}
