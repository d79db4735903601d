// URDF reading: tinyxml pre-checks with locations, then urdfdom for the values.
#include "engine/model/urdf_reader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <mutex>
#include <vector>

#include "engine/core/file_io.h"
#include "engine/model/inertia.h"
#include "engine/model/mesh_loader.h"
#include "engine/model/primitive_meshes.h"

namespace flotilla::model {
namespace {

// Collects urdfdom's console_bridge messages instead of printing them, for the life of the object.
// console_bridge's handler is process-wide, so parses are serialised by a mutex.
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::vector<std::string> errors_;
};

SourceLocation at(const std::string& path, const TiXmlBase* node) {
  if (node == nullptr) return {path, 0, 0};
  return {path, node->Row(), node->Column()};
}

const TiXmlAttribute* find_attribute(const TiXmlElement* e, const std::string& name) {
  for (const TiXmlAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (name == a->Name()) return a;
  }
  return nullptr;
}

// Location of attribute `name` of `e`, or of `e` when it has no such attribute.
SourceLocation at_attribute(const std::string& path, const TiXmlElement* e,
                            const std::string& name) {
  const TiXmlAttribute* a = find_attribute(e, name);
  return a != nullptr ? at(path, a) : at(path, e);
}

std::vector<const TiXmlElement*> children(const TiXmlElement* parent, const char* tag) {
  std::vector<const TiXmlElement*> out;
  if (parent == nullptr) return out;
  for (const TiXmlElement* e = parent->FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag)) {
    out.push_back(e);
  }
  return out;
}

// The shape element (<mesh>, <box>, ...) inside a <visual> or <collision>.
const TiXmlElement* shape_element(const TiXmlElement* part) {
  const TiXmlElement* geometry = part != nullptr ? part->FirstChildElement("geometry") : nullptr;
  return geometry != nullptr ? geometry->FirstChildElement() : part;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

class UrdfReader {
 public:
  UrdfReader(const std::string& path, BoatModel& model, DiagnosticSink& sink)
      : path_(path), model_(model), sink_(sink) {}

  std::optional<SidecarRef> read(const std::string& text);

 private:
  bool check_structure(const TiXmlElement* robot);
  std::optional<SidecarRef> read_extension(const TiXmlElement* robot);
  void parse_with_urdfdom(const std::string& text, const TiXmlElement* robot,
                          const TiXmlElement* link_element);
  void read_inertial(const urdf::Link& link, const TiXmlElement* link_element);
  void read_visuals(const urdf::Link& link, const TiXmlElement* link_element);
  void read_collisions(const urdf::Link& link, const TiXmlElement* link_element);
  const TriangleMesh* mesh(const urdf::Mesh& m, const TiXmlElement* shape);

  const std::string& path_;
  BoatModel& model_;
  DiagnosticSink& sink_;
  std::map<std::string, std::optional<TriangleMesh>> meshes_;  // by resolved path
};

std::optional<SidecarRef> UrdfReader::read(const std::string& text) {
  TiXmlDocument doc;
  doc.SetTabSize(1);  // columns count characters
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    sink_.error({path_, doc.ErrorRow(), doc.ErrorCol()},
                std::string("malformed XML: ") + doc.ErrorDesc());
    return std::nullopt;
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    sink_.error(at(path_, robot), "the root element of a URDF must be <robot>");
    return std::nullopt;
  }
  if (const char* name = robot->Attribute("name")) model_.name = name;
  std::optional<SidecarRef> sidecar = read_extension(robot);
  if (!check_structure(robot)) return sidecar;
  parse_with_urdfdom(text, robot, children(robot, "link").front());
  return sidecar;
}

bool UrdfReader::check_structure(const TiXmlElement* robot) {
  const auto links = children(robot, "link");
  if (links.empty()) {
    sink_.error(at(path_, robot), "URDF has no <link>",
                "a boat model is one <link> with <inertial>, <visual> and <collision>");
    return false;
  }
  if (links.size() > 1) {
    const char* name = links[1]->Attribute("name");
    sink_.error(at(path_, links[1]),
                std::string("a boat model has exactly one <link>; found a second one '") +
                    (name != nullptr ? name : "") + "'",
                "Flotilla simulates a boat as one rigid body: merge the parts into one link");
    return false;
  }
  return true;
}

std::optional<SidecarRef> UrdfReader::read_extension(const TiXmlElement* robot) {
  const auto ext = children(robot, "flotilla");
  if (ext.empty()) {
    sink_.error(at(path_, robot), "URDF has no <flotilla sidecar=\"...\"/> element",
                "add <flotilla sidecar=\"NAME.yaml\"/> inside <robot> to name the boat's parameter "
                "file");
    return std::nullopt;
  }
  if (ext.size() > 1) {
    sink_.error(at(path_, ext[1]), "more than one <flotilla> element");
  }
  const TiXmlElement* e = ext.front();
  for (const TiXmlAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::string(a->Name()) != "sidecar") {
      sink_.error(at(path_, a), std::string("unknown attribute '") + a->Name() + "' of <flotilla>",
                  "<flotilla> takes only sidecar=\"FILE.yaml\"");
    }
  }
  const char* file = e->Attribute("sidecar");
  if (file == nullptr || std::string(file).empty()) {
    sink_.error(at(path_, e), "<flotilla> needs a sidecar=\"FILE.yaml\" attribute");
    return std::nullopt;
  }
  return SidecarRef{file, resolve_relative(path_, file), at_attribute(path_, e, "sidecar")};
}

void UrdfReader::parse_with_urdfdom(const std::string& text, const TiXmlElement* robot,
                                    const TiXmlElement* link_element) {
  urdf::ModelInterfaceSharedPtr parsed;
  std::vector<std::string> errors;
  {
    ConsoleCapture capture;
    parsed = urdf::parseURDF(text);
    errors = capture.errors();
  }
  // urdfdom logs some problems (a bad number in a <visual>) and still returns a model without the
  // offending part: any logged error rejects the file.
  if (!parsed || !errors.empty()) {
    std::string message = "urdfdom rejected the URDF";
    for (std::size_t i = 0; i < errors.size(); ++i) message += (i == 0 ? ": " : "; ") + errors[i];
    // urdfdom names the link in brackets when the problem is inside it.
    const char* link_name = link_element->Attribute("name");
    const bool in_link = link_name != nullptr &&
                         message.find(std::string("[") + link_name + "]") != std::string::npos;
    sink_.error(at(path_, in_link ? link_element : robot), message);
    return;
  }
  const urdf::LinkConstSharedPtr link = parsed->getRoot();
  if (!link) {
    sink_.error(at(path_, robot), "URDF has no root link");
    return;
  }
  read_inertial(*link, link_element);
  read_visuals(*link, link_element);
  read_collisions(*link, link_element);
}

void UrdfReader::read_inertial(const urdf::Link& link, const TiXmlElement* link_element) {
  const TiXmlElement* inertial = link_element->FirstChildElement("inertial");
  if (!link.inertial || inertial == nullptr) {
    sink_.error(at(path_, link_element), "link '" + link.name + "' has no <inertial>",
                "give the hull's mass and inertia: <inertial><mass value=\"10\"/><inertia .../>"
                "</inertial>");
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (!(in.mass > 0.0)) {
    sink_.error(at_attribute(path_, mass != nullptr ? mass : inertial, "value"),
                "mass must be > 0 kg, got " + format_g(in.mass));
  } else {
    model_.mass_kg = in.mass;
  }
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Isometry3d origin = to_isometry(in.origin);
  const Eigen::Matrix3d body = origin.linear() * tensor * origin.linear().transpose();
  const InertiaCheck check = check_inertia(body);
  if (!check.moments_kgm2) {
    sink_.error(at(path_, inertia != nullptr ? inertia : inertial), check.problem.message,
                check.problem.hint);
  } else {
    model_.inertia_kgm2 = *check.moments_kgm2;
  }
  model_.com_m = origin.translation();
}

const TriangleMesh* UrdfReader::mesh(const urdf::Mesh& m, const TiXmlElement* shape) {
  const SourceLocation where = at_attribute(path_, shape, "filename");
  std::string file = m.filename;
  if (file.starts_with("package://")) {
    sink_.error(where, "package:// mesh paths are not supported ('" + file + "')",
                "write the path relative to the URDF file, e.g. filename=\"meshes/hull.obj\"");
    return nullptr;
  }
  if (file.starts_with("file://")) file = file.substr(7);
  const std::string resolved = resolve_relative(path_, file);
  auto it = meshes_.find(resolved);
  if (it == meshes_.end()) {
    it = meshes_.emplace(resolved, load_mesh(resolved, file, where, sink_)).first;
  }
  return it->second ? &*it->second : nullptr;
}

void UrdfReader::read_visuals(const urdf::Link& link, const TiXmlElement* link_element) {
  const auto elements = children(link_element, "visual");
  for (std::size_t i = 0; i < link.visual_array.size() && i < elements.size(); ++i) {
    const urdf::Visual& v = *link.visual_array[i];
    VisualPart part;
    part.link = link.name;
    part.origin = to_isometry(v.origin);
    if (v.material) {
      const urdf::Color& c = v.material->color;
      part.rgba = {c.r, c.g, c.b, c.a};
    }
    const urdf::Geometry& g = *v.geometry;
    if (g.type == urdf::Geometry::MESH) {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const TriangleMesh* tm = mesh(m, shape_element(elements[i]));
      if (tm == nullptr) continue;
      part.mesh_path = resolve_relative(
          path_, m.filename.starts_with("file://") ? m.filename.substr(7) : m.filename);
      part.scale = {m.scale.x, m.scale.y, m.scale.z};
      part.mesh = *tm;
    } else if (g.type == urdf::Geometry::BOX) {
      const auto& b = static_cast<const urdf::Box&>(g);
      part.mesh = box_mesh(Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z).cast<float>());
    } else if (g.type == urdf::Geometry::CYLINDER) {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      part.mesh = cylinder_mesh(static_cast<float>(c.radius), static_cast<float>(c.length));
    } else {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      part.mesh = sphere_mesh(static_cast<float>(s.radius));
    }
    model_.visuals.push_back(std::move(part));
  }
}

void UrdfReader::read_collisions(const urdf::Link& link, const TiXmlElement* link_element) {
  const auto elements = children(link_element, "collision");
  if (link.collision_array.empty()) {
    sink_.error(at(path_, link_element), "link '" + link.name + "' has no <collision>",
                "add a <collision> with a <box> of the hull's size");
    return;
  }
  bool any = false;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  auto extend = [&](const Eigen::Vector3d& p) {
    lo = any ? lo.cwiseMin(p) : p;
    hi = any ? hi.cwiseMax(p) : p;
    any = true;
  };
  for (std::size_t i = 0; i < link.collision_array.size() && i < elements.size(); ++i) {
    const urdf::Collision& c = *link.collision_array[i];
    const Eigen::Isometry3d t = to_isometry(c.origin);
    const urdf::Geometry& g = *c.geometry;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    if (g.type == urdf::Geometry::MESH) {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const TriangleMesh* tm = mesh(m, shape_element(elements[i]));
      if (tm == nullptr) continue;
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      for (const auto& v : tm->vertices) extend(t * v.cast<double>().cwiseProduct(scale));
      continue;
    }
    if (g.type == urdf::Geometry::BOX) {
      const auto& b = static_cast<const urdf::Box&>(g);
      half = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z) / 2.0;
    } else if (g.type == urdf::Geometry::CYLINDER) {
      const auto& cy = static_cast<const urdf::Cylinder&>(g);
      half = Eigen::Vector3d(cy.radius, cy.radius, cy.length / 2.0);
    } else {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      half = Eigen::Vector3d::Constant(s.radius);
    }
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p((corner & 1) ? half.x() : -half.x(),
                              (corner & 2) ? half.y() : -half.y(),
                              (corner & 4) ? half.z() : -half.z());
      extend(t * p);
    }
  }
  if (!any) return;
  const Eigen::Vector3d size = hi - lo;
  if (!(size.minCoeff() > 0.0)) {
    sink_.error(at(path_, elements.front()),
                "collision geometry of link '" + link.name + "' has zero size along an axis");
    return;
  }
  model_.collision_box_m = size;
  model_.collision_center_m = (hi + lo) / 2.0;
}

}  // namespace

std::optional<SidecarRef> read_urdf(const std::string& text, const std::string& path,
                                    BoatModel& model, DiagnosticSink& sink) {
  UrdfReader reader(path, model, sink);
  return reader.read(text);
}

}  // namespace flotilla::model
