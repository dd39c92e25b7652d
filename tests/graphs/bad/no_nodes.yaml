cellmap: 1
description: a graph without its node list
