#include "value_codec.hpp"

#include <octomap/OcTree.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/edits.hpp"
#include "cellmap/types/metrics.hpp"
#include "cellmap/types/occupancy.hpp"
#include "cellmap/types/robot.hpp"
#include "cellmap/types/scans.hpp"
#include "cellmap/types/transform.hpp"
#include "cellmap/types/zones.hpp"

namespace cellmap::engine {

namespace {

// Raw bytes as the machine that wrote them holds them (Eigen's fixed-size types included): a cache is read back
// by the build that wrote it (the plugin's library is part of every key).
struct Writer {
  std::string& s;
  template <class T>
  void pod(const T& v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(std::string_view v) {
    pod<std::uint64_t>(v.size());
    s.append(v.data(), v.size());
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void iso(const Eigen::Isometry3d& t) { pod(t.matrix()); }
};

struct Reader {
  std::string_view b;
  std::size_t p = 0;
  void need(std::size_t n) const {
    if (n > b.size() - p) throw std::runtime_error("truncated");
  }
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b.data() + p, sizeof v);
    p += sizeof v;
    return v;
  }
  std::size_t count(std::size_t each) {
    const auto n = pod<std::uint64_t>();
    if (each && n > (b.size() - p) / each) throw std::runtime_error("a count larger than the entry");
    return static_cast<std::size_t>(n);
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string v(b.substr(p, n));
    p += n;
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const std::size_t n = count(sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), b.data() + p, n * sizeof(T));  // an empty vector's data() may be null
    p += n * sizeof(T);
    return v;
  }
  Eigen::Isometry3d iso() {
    Eigen::Isometry3d t;
    t.matrix() = pod<Eigen::Matrix4d>();
    return t;
  }
};

template <class T>
const T* as(const Data& d) {
  return d.type_name() == T::kType ? static_cast<const T*>(&d) : nullptr;
}

void put_cloud(Writer& w, const PointCloud& c) {
  w.vec(c.points);
  w.vec(c.normals);
  w.vec(c.colors);
  w.str(c.frame);
}
std::shared_ptr<PointCloud> get_cloud(Reader& r) {
  auto c = std::make_shared<PointCloud>();
  c->points = r.vec<Eigen::Vector3f>();
  c->normals = r.vec<Eigen::Vector3f>();
  c->colors = r.vec<std::uint32_t>();
  c->frame = r.str();
  return c;
}

void put_mesh(Writer& w, const TriangleMesh& m) {
  w.vec(m.vertices);
  w.vec(m.triangles);
  w.vec(m.vertex_normals);
  w.pod<std::uint64_t>(m.group_names.size());
  for (const auto& g : m.group_names) w.str(g);
  w.vec(m.triangle_group);
  w.str(m.frame);
}
std::shared_ptr<TriangleMesh> get_mesh(Reader& r) {
  auto m = std::make_shared<TriangleMesh>();
  m->vertices = r.vec<Eigen::Vector3f>();
  m->triangles = r.vec<std::array<std::uint32_t, 3>>();
  m->vertex_normals = r.vec<Eigen::Vector3f>();
  m->group_names.resize(r.count(8));
  for (auto& g : m->group_names) g = r.str();
  m->triangle_group = r.vec<std::uint32_t>();
  m->frame = r.str();
  return m;
}

void put_metric(Writer& w, const MetricValue& v) {
  w.pod<std::uint8_t>(static_cast<std::uint8_t>(v.index()));
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>) w.str(x);
        else if constexpr (std::is_same_v<T, std::vector<double>>) w.vec(x);
        else w.pod(x);
      },
      v);
}
MetricValue get_metric(Reader& r) {
  switch (r.pod<std::uint8_t>()) {
    case 0: return r.pod<double>();
    case 1: return r.pod<std::int64_t>();
    case 2: return r.str();
    case 3: return r.vec<double>();
    default: throw std::runtime_error("a metric of no known kind");
  }
}

// The whole tree (.ot, with probabilities) and the sensor model it was made with, which .ot does not keep.
void put_tree(Writer& w, const octomap::OcTree& t) {
  for (double v : {t.getOccupancyThres(), t.getProbHit(), t.getProbMiss(), t.getClampingThresMin(), t.getClampingThresMax()})
    w.pod(v);
  std::ostringstream os;
  t.write(os);
  w.str(os.str());
}
std::shared_ptr<octomap::OcTree> get_tree(Reader& r) {
  std::array<double, 5> p{};
  for (auto& v : p) v = r.pod<double>();
  std::istringstream is(r.str());
  std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(is));
  auto* t = dynamic_cast<octomap::OcTree*>(a.get());
  if (!t) throw std::runtime_error("not an OcTree");
  a.release();
  std::shared_ptr<octomap::OcTree> tree(t);
  tree->setOccupancyThres(p[0]);
  tree->setProbHit(p[1]);
  tree->setProbMiss(p[2]);
  tree->setClampingThresMin(p[3]);
  tree->setClampingThresMax(p[4]);
  return tree;
}

void put_zone(Writer& w, const Zone& z) {
  w.str(z.name);
  w.pod(static_cast<std::int32_t>(z.kind));
  w.pod(static_cast<std::int32_t>(z.shape));
  w.str(z.frame);
  w.iso(z.pose);
  w.pod(z.size);
  w.vec(z.polygon);
  for (double v : {z.z_min, z.z_max}) w.pod(v);
  w.pod(z.normal);
  for (double v : {z.offset, z.speed_limit}) w.pod(v);
  w.pod<std::uint64_t>(z.attributes.size());
  for (const auto& [k, v] : z.attributes) {
    w.str(k);
    w.str(v);
  }
}
Zone get_zone(Reader& r) {
  Zone z;
  z.name = r.str();
  z.kind = static_cast<Zone::Kind>(r.pod<std::int32_t>());
  z.shape = static_cast<Zone::Shape>(r.pod<std::int32_t>());
  z.frame = r.str();
  z.pose = r.iso();
  z.size = r.pod<Eigen::Vector3d>();
  z.polygon = r.vec<Eigen::Vector2d>();
  z.z_min = r.pod<double>();
  z.z_max = r.pod<double>();
  z.normal = r.pod<Eigen::Vector3d>();
  z.offset = r.pod<double>();
  z.speed_limit = r.pod<double>();
  for (std::size_t n = r.count(16); n > 0; --n) {
    std::string k = r.str();
    z.attributes[k] = r.str();
  }
  return z;
}

}  // namespace

bool encode_value(const Data& d, std::string& out) {
  Writer w{out};
  if (auto* c = as<PointCloud>(d)) {
    put_cloud(w, *c);
  } else if (auto* m = as<TriangleMesh>(d)) {
    put_mesh(w, *m);
  } else if (auto* t = as<RigidTransform>(d)) {
    w.iso(t->transform);
    w.str(t->source_frame);
    w.str(t->target_frame);
  } else if (auto* o = as<OccupancyMap>(d)) {
    w.str(o->frame);
    w.pod<std::uint8_t>(o->tree ? 1 : 0);
    if (o->tree) put_tree(w, *o->tree);
  } else if (auto* r = as<MetricReport>(d)) {
    w.pod<std::uint64_t>(r->values.size());
    for (const auto& [k, v] : r->values) {
      w.str(k);
      put_metric(w, v);
    }
  } else if (auto* e = as<VoxelEditSet>(d)) {
    w.str(e->frame);
    w.pod<std::uint64_t>(e->edits.size());
    for (const auto& x : e->edits) {
      w.pod(static_cast<std::int32_t>(x.op));
      w.pod(x.a);
      w.pod(x.b);
      w.str(x.source);
    }
  } else if (auto* z = as<ZoneSet>(d)) {
    w.str(z->frame);
    w.pod<std::uint64_t>(z->zones.size());
    for (const auto& x : z->zones) put_zone(w, x);
  } else if (auto* s = as<ScanSet>(d)) {
    w.str(s->frame);
    w.pod(s->disagreement);
    w.pod(s->noise);
    w.pod(s->range_share);
    w.pod<std::uint8_t>(s->cloud ? 1 : 0);
    if (s->cloud) put_cloud(w, *s->cloud);
    w.pod<std::uint64_t>(s->scans.size());
    for (const auto& x : s->scans) {
      w.pod(x.origin);
      w.pod<std::uint64_t>(x.begin);
      w.pod<std::uint64_t>(x.end);
    }
  } else if (auto* rm = as<RobotModel>(d)) {
    for (const auto* v : {&rm->name, &rm->base_frame, &rm->urdf_path}) w.str(*v);
    w.pod<std::uint64_t>(rm->joints.size());
    for (const auto& [k, v] : rm->joints) {
      w.str(k);
      w.pod(v);
    }
    w.pod<std::uint64_t>(rm->links.size());
    for (const auto& l : rm->links) {
      w.str(l.name);
      w.iso(l.pose);
      w.pod<std::uint8_t>(l.on_base ? 1 : 0);
      for (const auto* shapes : {&l.shapes, &l.surface}) {
        w.pod<std::uint64_t>(shapes->size());
        for (const auto& sh : *shapes) {
          w.pod(static_cast<std::int32_t>(sh.kind));
          w.iso(sh.origin);
          w.pod(sh.size);
          w.pod<std::uint8_t>(sh.mesh ? 1 : 0);
          if (sh.mesh) put_mesh(w, *sh.mesh);
          w.str(sh.source);
        }
      }
      w.pod<std::uint64_t>(l.moved_by.size());
      for (const auto& jm : l.moved_by) {
        w.str(jm.joint);
        w.pod<std::uint8_t>(jm.prismatic ? 1 : 0);
        w.pod(jm.axis);
        w.pod(jm.origin);
        w.pod(jm.multiplier);
      }
    }
    w.pod<std::uint8_t>(rm->foot ? 1 : 0);
    if (rm->foot) w.pod(*rm->foot);
  } else {
    return false;
  }
  return true;
}

DataPtr decode_value(std::string_view type, std::string_view bytes) {
  Reader r{bytes};
  DataPtr out;
  if (type == PointCloud::kType) {
    out = get_cloud(r);
  } else if (type == TriangleMesh::kType) {
    out = get_mesh(r);
  } else if (type == RigidTransform::kType) {
    auto t = std::make_shared<RigidTransform>();
    t->transform = r.iso();
    t->source_frame = r.str();
    t->target_frame = r.str();
    out = t;
  } else if (type == OccupancyMap::kType) {
    auto o = std::make_shared<OccupancyMap>();
    o->frame = r.str();
    if (r.pod<std::uint8_t>()) o->tree = get_tree(r);
    out = o;
  } else if (type == MetricReport::kType) {
    auto m = std::make_shared<MetricReport>();
    for (std::size_t n = r.count(9); n > 0; --n) {
      std::string k = r.str();
      m->values.emplace_back(std::move(k), get_metric(r));
    }
    out = m;
  } else if (type == VoxelEditSet::kType) {
    auto e = std::make_shared<VoxelEditSet>();
    e->frame = r.str();
    e->edits.resize(r.count(60));
    for (auto& x : e->edits) {
      x.op = static_cast<VoxelEdit::Op>(r.pod<std::int32_t>());
      x.a = r.pod<Eigen::Vector3d>();
      x.b = r.pod<Eigen::Vector3d>();
      x.source = r.str();
    }
    out = e;
  } else if (type == ZoneSet::kType) {
    auto z = std::make_shared<ZoneSet>();
    z->frame = r.str();
    for (std::size_t n = r.count(8); n > 0; --n) z->zones.push_back(get_zone(r));
    out = z;
  } else if (type == ScanSet::kType) {
    auto s = std::make_shared<ScanSet>();
    s->frame = r.str();
    s->disagreement = r.pod<double>();
    s->noise = r.pod<double>();
    s->range_share = r.pod<double>();
    if (r.pod<std::uint8_t>()) s->cloud = get_cloud(r);
    s->scans.resize(r.count(40));
    for (auto& x : s->scans) {
      x.origin = r.pod<Eigen::Vector3d>();
      x.begin = r.pod<std::uint64_t>();
      x.end = r.pod<std::uint64_t>();
    }
    out = s;
  } else if (type == RobotModel::kType) {
    auto m = std::make_shared<RobotModel>();
    for (auto* v : {&m->name, &m->base_frame, &m->urdf_path}) *v = r.str();
    for (std::size_t n = r.count(16); n > 0; --n) {
      std::string k = r.str();
      m->joints[k] = r.pod<double>();
    }
    m->links.resize(r.count(8));
    for (auto& l : m->links) {
      l.name = r.str();
      l.pose = r.iso();
      l.on_base = r.pod<std::uint8_t>() != 0;
      for (auto* shapes : {&l.shapes, &l.surface}) {
        shapes->resize(r.count(8));
        for (auto& sh : *shapes) {
          sh.kind = static_cast<LinkShape::Kind>(r.pod<std::int32_t>());
          sh.origin = r.iso();
          sh.size = r.pod<Eigen::Vector3d>();
          if (r.pod<std::uint8_t>()) sh.mesh = get_mesh(r);
          sh.source = r.str();
        }
      }
      l.moved_by.resize(r.count(16));
      for (auto& jm : l.moved_by) {
        jm.joint = r.str();
        jm.prismatic = r.pod<std::uint8_t>() != 0;
        jm.axis = r.pod<Eigen::Vector3d>();
        jm.origin = r.pod<Eigen::Vector3d>();
        jm.multiplier = r.pod<double>();
      }
    }
    if (r.pod<std::uint8_t>()) m->foot = r.pod<double>();
    out = m;
  } else {
    throw std::runtime_error("no file form for type '" + std::string(type) + "'");
  }
  if (r.p != bytes.size()) throw std::runtime_error("bytes after the value");
  return out;
}

}  // namespace cellmap::engine
