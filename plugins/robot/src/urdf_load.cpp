#include <fmt/format.h>

#include <console_bridge/console.h>
#include <spdlog/spdlog.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "cellmap/error.hpp"
#include "description.hpp"
#include "mesh_io.hpp"

namespace cellmap::robot {
namespace fs = std::filesystem;

namespace {
Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

JointDesc::Type to_type(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE: return JointDesc::Type::Revolute;
    case urdf::Joint::CONTINUOUS: return JointDesc::Type::Continuous;
    case urdf::Joint::PRISMATIC: return JointDesc::Type::Prismatic;
    case urdf::Joint::FLOATING: return JointDesc::Type::Floating;
    case urdf::Joint::PLANAR: return JointDesc::Type::Planar;
    default: return JointDesc::Type::Fixed;
  }
}

// urdfdom says why it refused a file only through console_bridge. While it parses, its errors are collected
// here for the error line and its warnings passed to the log; the handler is process-wide, hence the lock.
class UrdfdomMessages final : public console_bridge::OutputHandler {
 public:
  explicit UrdfdomMessages(std::string file) : file_(std::move(file)) { console_bridge::useOutputHandler(this); }
  ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ += (errors_.empty() ? "" : "; ") + text;
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) spdlog::warn("{}: urdfdom: {}", file_, text);
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string file_;
  std::string errors_;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Line of the first <tag ... name="NAME"> in the XML, 0 when there is none (tinyxml's row is not exposed).
int xml_line(const std::string& xml, const std::string& tag, const std::string& name) {
  std::string quoted;
  for (char c : name) quoted += std::string(std::strchr(".^$|()[]{}*+?\\", c) && c ? "\\" : "") + c;
  const std::regex re("<" + tag + "\\s[^>]*name\\s*=\\s*[\"']" + quoted + "[\"']");
  std::smatch m;
  if (!std::regex_search(xml, m, re)) return 0;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + m.position(0), '\n'));
}

std::string located(const fs::path& urdf, int line) {
  return line > 0 ? fmt::format("{}: line {}", urdf.string(), line) : urdf.string();
}

// ROS-Industrial and many vendors ship only xacro macros; urdfdom would say "no link elements found" of one, or
// read it with its macros unexpanded. A xacro element or a $(...) substitution left in the text is the sign (an
// expanded file may keep the xmlns:xacro declaration, so that alone is not).
void refuse_xacro(const fs::path& urdf, const std::string& xml) {
  std::size_t at = xml.find("<xacro:");
  if (at == std::string::npos) at = xml.find("$(find ");
  if (at == std::string::npos) return;
  const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::size_t end = std::min(xml.find_first_of(" >\n", at + 1), at + 40);
  throw Error(fmt::format("{}: a xacro file, not a URDF ('{}' is not expanded): expand it first with ROS's xacro "
                          "(`xacro {} > robot.urdf`, with its packages on ROS_PACKAGE_PATH) and give that file",
                          located(urdf, line), xml.substr(at, end - at), urdf.filename().string()));
}

// The line urdfdom's reason points at: the joint it names, else the link.
int line_of_reason(const std::string& xml, const std::string& reason) {
  std::smatch m;
  for (const char* tag : {"joint", "link"})
    if (std::regex_search(reason, m, std::regex(std::string(tag) + " \\[([^\\]]*)\\]")))
      if (const int l = xml_line(xml, tag, m[1].str())) return l;
  return 0;
}

// urdfdom accepts a link that is the child of two joints (it keeps the last parent), and the tree walk below
// would then recurse around the loop without end.
void refuse_loops(const urdf::ModelInterface& model, const fs::path& urdf, const std::string& xml) {
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, j] : model.joints_) {
    if (!j) continue;
    auto [it, fresh] = parent_joint.emplace(j->child_link_name, name);
    if (!fresh) {
      const auto& [first, second] = std::minmax(it->second, name);
      const int l1 = xml_line(xml, "joint", first), l2 = xml_line(xml, "joint", second);
      const std::string& later = l2 >= l1 ? second : first;
      throw Error(fmt::format("{}: joint '{}': link '{}' is already the child of joint '{}': a kinematic loop "
                              "(a URDF is a tree, every link has one parent)",
                              located(urdf, std::max(l1, l2)), later, j->child_link_name,
                              later == first ? second : first));
    }
  }
}

struct MeshCache {
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>> meshes;
};

// "URDF: line N: link 'NAME': what", the line of the link's element.
[[noreturn]] void link_error(const fs::path& urdf, const std::string& xml, const std::string& link,
                             const std::string& what) {
  throw Error(fmt::format("{}: link '{}': {}", located(urdf, xml_line(xml, "link", link)), link, what));
}

// A zero or non-finite scale flattens the mesh to nothing, and the robot would be sampled without that link
// (a negative one mirrors it, as URDFs do to build a left arm from the right one's meshes).
void check_mesh_scale(const Eigen::Vector3d& scale, const std::string& file, const fs::path& urdf,
                      const std::string& xml, const std::string& link) {
  if (scale.allFinite() && (scale.array() != 0).all()) return;
  link_error(urdf, xml, link,
             fmt::format("mesh '{}' has scale ({} {} {}): every axis must be finite and non-zero", file, scale.x(),
                         scale.y(), scale.z()));
}

// A primitive with no surface would drop the link from the sampled robot without a word.
void check_primitive(const LinkShape& s, const fs::path& urdf, const std::string& xml, const std::string& link) {
  const Eigen::Vector3d& d = s.size;
  const bool box = s.kind == LinkShape::Kind::Box;
  const double surface = box ? d.x() * d.y() + d.y() * d.z() + d.z() * d.x() : d.x();  // else a radius
  if (d.allFinite() && surface > 0) return;
  const char* kind = box ? "box" : s.kind == LinkShape::Kind::Cylinder ? "cylinder" : "sphere";
  link_error(urdf, xml, link, fmt::format("{} of size ({} {} {}) has no surface", kind, d.x(), d.y(), d.z()));
}

// Only the kind of geometry asked for is loaded: a URDF whose links declare only the other kind would give a
// robot of no surface, and the referencing and self-filter would run against nothing.
void refuse_lost_geometry(const urdf::ModelInterface& model, const RobotDescription& d, Geometry geometry,
                          const fs::path& urdf, const std::string& xml) {
  for (const auto& l : d.links)
    if (!l.shapes.empty()) return;
  std::size_t other = 0;
  std::string first;
  for (const auto& [name, link] : model.links_) {
    if (!link || (geometry == Geometry::Collision ? link->visual_array.empty() : link->collision_array.empty()))
      continue;
    if (first.empty()) first = name;
    ++other;
  }
  if (other == 0 || geometry == Geometry::Surface) return;  // no geometry at all, or the surface took what there was
  const bool collision = geometry == Geometry::Collision;
  link_error(urdf, xml, first,
             fmt::format("no link has {} geometry, but {} declare {} geometry: set robot.model's geometry: {}",
                         collision ? "collision" : "visual", other, collision ? "visual" : "collision",
                         collision ? "visual" : "collision"));
}

LinkShape make_shape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& link,
                     const fs::path& urdf, const std::string& xml, const PackageLookup& lookup, MeshCache& cache) {
  LinkShape s;
  s.origin = to_iso(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      s.kind = LinkShape::Kind::Box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      s.kind = LinkShape::Kind::Cylinder;
      s.size = Eigen::Vector3d(c.radius, c.length, 0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.kind = LinkShape::Kind::Sphere;
      s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(g).radius, 0, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      s.kind = LinkShape::Kind::Mesh;
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      check_mesh_scale(scale, m.filename, urdf, xml, link);
      fs::path path;
      try {
        path = resolve_uri(m.filename, urdf.parent_path(), lookup);
      } catch (const Error& e) {
        throw Error(fmt::format("{}: link '{}': {}", urdf.string(), link, e.what()));
      }
      s.source = path.string();
      const auto key = std::make_pair(path.string(), std::array<double, 3>{scale.x(), scale.y(), scale.z()});
      auto& slot = cache.meshes[key];
      if (!slot) {
        if (!fs::is_regular_file(path))
          link_error(urdf, xml, link, fmt::format("mesh '{}' not found (resolved to {})", m.filename, path.string()));
        try {
          slot = load_mesh(path, scale);
        } catch (const Error& e) {
          link_error(urdf, xml, link, e.what());
        }
      }
      s.mesh = slot;
      s.size = scale;
      break;
    }
  }
  if (s.kind != LinkShape::Kind::Mesh) check_primitive(s, urdf, xml, link);
  return s;
}
// A link's shapes of `geometry`. Surface: the visual geometry where the link declares it, else its collision
// geometry. The surface is a default, so a visual mesh that does not load (a description shipped without its
// visual files, say) must not fail a robot whose collision geometry loads: that link's collision geometry stands
// in, and `fallbacks` says why.
std::vector<LinkShape> link_shapes(const urdf::Link& link, Geometry geometry, const fs::path& urdf,
                                   const std::string& xml, const PackageLookup& lookup, MeshCache& cache,
                                   std::vector<std::string>& fallbacks) {
  const auto declares = [](const auto& array) {
    return std::any_of(array.begin(), array.end(), [](const auto& g) { return g && g->geometry; });
  };
  std::vector<LinkShape> shapes;
  const auto load = [&](const auto& array) {
    for (const auto& g : array)
      if (g && g->geometry) shapes.push_back(make_shape(*g->geometry, g->origin, link.name, urdf, xml, lookup, cache));
  };
  const bool visual = declares(link.visual_array), collision = declares(link.collision_array);
  if (geometry == Geometry::Collision || (geometry == Geometry::Surface && !visual)) {
    load(link.collision_array);
  } else if (geometry == Geometry::Visual || !collision) {
    load(link.visual_array);
  } else {
    try {
      load(link.visual_array);
    } catch (const Error& e) {
      shapes.clear();
      load(link.collision_array);
      fallbacks.push_back(fmt::format("link '{}': {}", link.name, e.what()));
    }
  }
  return shapes;
}

}  // namespace

std::vector<RobotDescription> load_urdf(const fs::path& urdf, const std::vector<Geometry>& geometries,
                                        const PackageLookup& lookup) {
  if (geometries.empty()) throw Error(urdf.string() + ": load_urdf: no geometry asked for");
  const Geometry geometry = geometries.front();
  if (!fs::is_regular_file(urdf)) throw Error(urdf.string() + ": file not found");
  const std::string xml = read_text(urdf);
  refuse_xacro(urdf, xml);
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    static std::mutex console_mu;
    std::lock_guard<std::mutex> lock(console_mu);
    UrdfdomMessages messages(urdf.string());
    model = urdf::parseURDF(xml);
    reason = messages.errors();
  }
  if (!model)
    throw Error(fmt::format("{}: not a valid URDF: urdfdom: {}", located(urdf, line_of_reason(xml, reason)),
                            reason.empty() ? "no reason given" : reason));
  if (!model->getRoot()) throw Error(urdf.string() + ": URDF has no root link");
  refuse_loops(*model, urdf, xml);

  RobotDescription d;
  d.name = model->getName();
  d.urdf_path = urdf.string();
  d.root = model->getRoot()->name;
  MeshCache cache;

  // Depth-first from the root, so every joint's parent is posed before it.
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& link) {
    RobotLink rl;
    rl.name = link->name;
    rl.shapes = link_shapes(*link, geometry, urdf, xml, lookup, cache, d.surface_fallbacks);
    d.links.push_back(std::move(rl));
    for (const auto& child : link->child_links) {
      const auto& j = child->parent_joint;
      JointDesc jd;
      jd.name = j->name;
      jd.parent = j->parent_link_name;
      jd.child = j->child_link_name;
      jd.type = to_type(j->type);
      jd.origin = to_iso(j->parent_to_joint_origin_transform);
      jd.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (jd.movable() && jd.axis.norm() < 1e-12)
        throw Error(fmt::format("{}: joint '{}' has a zero axis", urdf.string(), jd.name));
      if (jd.movable()) jd.axis.normalize();
      if ((jd.type == JointDesc::Type::Revolute || jd.type == JointDesc::Type::Prismatic) && j->limits) {
        jd.limited = true;
        jd.lower = j->limits->lower;
        jd.upper = j->limits->upper;
      }
      if (j->mimic) {
        jd.mimic = j->mimic->joint_name;
        jd.multiplier = j->mimic->multiplier;
        jd.offset = j->mimic->offset;
      }
      if (jd.type == JointDesc::Type::Floating || jd.type == JointDesc::Type::Planar)
        throw Error(fmt::format("{}: joint '{}': floating and planar joints are not supported", urdf.string(),
                                jd.name));
      d.joints.push_back(std::move(jd));
      visit(child);
    }
  };
  visit(model->getRoot());
  refuse_lost_geometry(*model, d, geometry, urdf, xml);
  for (const auto& j : d.joints)
    if (!j.mimic.empty() && std::none_of(d.joints.begin(), d.joints.end(), [&](auto& o) { return o.name == j.mimic; }))
      throw Error(fmt::format("{}: joint '{}' mimics unknown joint '{}'", urdf.string(), j.name, j.mimic));
  // The other geometries: the same links and joints, each link's shapes loaded again through the same cache,
  // so a mesh both geometries name (many URDFs give one file for both) is read once.
  std::vector<RobotDescription> out{d};
  for (std::size_t g = 1; g < geometries.size(); ++g) {
    RobotDescription other = d;
    other.surface_fallbacks.clear();
    for (auto& l : other.links)
      l.shapes = link_shapes(*model->getLink(l.name), geometries[g], urdf, xml, lookup, cache, other.surface_fallbacks);
    refuse_lost_geometry(*model, other, geometries[g], urdf, xml);
    out.push_back(std::move(other));
  }
  return out;
}

RobotDescription load_urdf(const fs::path& urdf, Geometry geometry, const PackageLookup& lookup) {
  return load_urdf(urdf, std::vector<Geometry>{geometry}, lookup).front();
}

}  // namespace cellmap::robot
