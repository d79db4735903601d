// Every URDF and mesh loading error, with its exact text including file, line and column.
#include <gtest/gtest.h>

#include "engine/model/boat_model.h"
#include "tests/model/model_test_files.h"

namespace flotilla::model {
namespace {

using testing::add_builtin_file;
using testing::load_error;
using testing::urdf_with_link;

// Line 4 of urdf_with_link's text; the link body starts there.
const std::string kInertial =
    "    <inertial><mass value=\"10\"/>"
    "<inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"0.9\" iyz=\"0\" izz=\"1.0\"/></inertial>\n";
const std::string kCollision =
    "    <collision><geometry><box size=\"1 0.5 0.2\"/></geometry></collision>\n";

// A model folder `dir` with `urdf` and an empty sidecar; returns the URDF's path.
std::string model(const std::string& dir, const std::string& urdf) {
  add_builtin_file(dir + "/boat.yaml", "format_version: 1\n");
  return add_builtin_file(dir + "/boat.urdf", urdf);
}

TEST(ModelErrors, MissingFile) {
  EXPECT_EQ(load_error("builtin:test/nowhere/boat.urdf"),
            "builtin:test/nowhere/boat.urdf: error: cannot read boat model file\n"
            "  hint: give the path of a .urdf file, or builtin:models/airboat/airboat.urdf");
}

TEST(ModelErrors, MalformedXml) {
  const std::string p =
      model("malformed", "<robot name=\"t\">\n  <link name=\"base\">\n</robot>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/malformed/boat.urdf:3:1: error: malformed XML: "
            "Error reading end tag.");
}

TEST(ModelErrors, RootIsNotRobot) {
  const std::string p = model("notrobot", "<?xml version=\"1.0\"?>\n<world name=\"t\"/>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/notrobot/boat.urdf:2:1: error: the root element of a URDF "
            "must be <robot>");
}

TEST(ModelErrors, NoLink) {
  const std::string p =
      model("nolink", "<robot name=\"t\">\n  <flotilla sidecar=\"boat.yaml\"/>\n</robot>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/nolink/boat.urdf:1:1: error: URDF has no <link>\n"
            "  hint: a boat model is one <link> with <inertial>, <visual> and <collision>");
}

TEST(ModelErrors, TwoLinks) {
  const std::string p = model("twolinks",
                              "<robot name=\"t\">\n"
                              "  <flotilla sidecar=\"boat.yaml\"/>\n"
                              "  <link name=\"base\"/>\n"
                              "  <link name=\"fan\"/>\n"
                              "</robot>\n");
  EXPECT_EQ(
      load_error(p),
      "builtin:test/twolinks/boat.urdf:4:3: error: a boat model has exactly one <link>; found "
      "a second one 'fan'\n"
      "  hint: Flotilla simulates a boat as one rigid body: merge the parts into one link");
}

TEST(ModelErrors, NoExtensionElement) {
  const std::string p = model("noext", "<robot name=\"t\">\n  <link name=\"base\">\n" + kInertial +
                                           kCollision + "  </link>\n</robot>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/noext/boat.urdf:1:1: error: URDF has no <flotilla sidecar=\"...\"/> "
            "element\n"
            "  hint: add <flotilla sidecar=\"NAME.yaml\"/> inside <robot> to name the boat's "
            "parameter file");
}

TEST(ModelErrors, ExtensionElementWithUnknownAttribute) {
  const std::string p = model("extattr",
                              "<robot name=\"t\">\n"
                              "  <flotilla sidecar=\"boat.yaml\" params=\"x\"/>\n"
                              "  <link name=\"base\">\n" +
                                  kInertial + kCollision + "  </link>\n</robot>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/extattr/boat.urdf:2:33: error: unknown attribute 'params' of <flotilla>\n"
            "  hint: <flotilla> takes only sidecar=\"FILE.yaml\"");
}

TEST(ModelErrors, MissingSidecar) {
  const std::string p = add_builtin_file("nosidecar/boat.urdf",
                                         urdf_with_link(kInertial + kCollision, "params.yaml"));
  EXPECT_EQ(load_error(p),
            "builtin:test/nosidecar/boat.urdf:2:13: error: sidecar file 'params.yaml' not found\n"
            "  hint: looked for 'builtin:test/nosidecar/params.yaml'");
}

TEST(ModelErrors, NoInertial) {
  const std::string p = model("noinertial", urdf_with_link(kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/noinertial/boat.urdf:3:3: error: link 'base' has no <inertial>\n"
            "  hint: give the hull's mass and inertia: <inertial><mass value=\"10\"/><inertia .../>"
            "</inertial>");
}

TEST(ModelErrors, NonPositiveMass) {
  const std::string p =
      model("mass",
            urdf_with_link("    <inertial>\n"
                           "      <mass value=\"0\"/>\n"
                           "      <inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"0.9\" iyz=\"0\" "
                           "izz=\"1.0\"/>\n"
                           "    </inertial>\n" +
                           kCollision));
  EXPECT_EQ(load_error(p), "builtin:test/mass/boat.urdf:5:13: error: mass must be > 0 kg, got 0");
}

TEST(ModelErrors, InertiaNotPositiveDefinite) {
  const std::string p = model(
      "inertia_pd", urdf_with_link("    <inertial>\n"
                                   "      <mass value=\"10\"/>\n"
                                   "      <inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"-0.9\" "
                                   "iyz=\"0\" izz=\"1.0\"/>\n"
                                   "    </inertial>\n" +
                                   kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/inertia_pd/boat.urdf:6:7: error: inertia tensor is not positive definite "
            "(principal moments -0.9, 0.25, 1 kg m^2)\n"
            "  hint: every principal moment of inertia must be > 0");
}

TEST(ModelErrors, InertiaTriangleInequality) {
  const std::string p = model(
      "inertia_tri", urdf_with_link("    <inertial>\n"
                                    "      <mass value=\"10\"/>\n"
                                    "      <inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" "
                                    "iyz=\"0\" izz=\"1.0\"/>\n"
                                    "    </inertial>\n" +
                                    kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/inertia_tri/boat.urdf:6:7: error: inertia tensor violates the triangle "
            "inequality: principal moments 0.1, 0.2, 1 kg m^2, but 0.1 + 0.2 < 1\n"
            "  hint: no rigid body has one principal moment larger than the sum of the other two");
}

TEST(ModelErrors, InertiaWithProductsOfInertia) {
  const std::string p =
      model("inertia_off",
            urdf_with_link("    <inertial>\n"
                           "      <mass value=\"10\"/>\n"
                           "      <inertia ixx=\"0.25\" ixy=\"0.05\" ixz=\"0\" iyy=\"0.9\" "
                           "iyz=\"0\" izz=\"1.0\"/>\n"
                           "    </inertial>\n" +
                           kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/inertia_off/boat.urdf:6:7: error: inertia tensor has products of inertia "
            "in the body frame (ixy=0.05, ixz=0, iyz=0)\n"
            "  hint: Flotilla needs the principal axes along the body axes (x forward, y left, z "
            "up): set ixy, ixz and iyz to 0 and the <inertial> origin's rpy to 0");
}

TEST(ModelErrors, InertiaRotatedByOriginIsRejectedUnlessAxisAligned) {
  // A quarter turn about z swaps Ixx and Iyy: still diagonal in the body frame, so accepted.
  const std::string p =
      model("inertia_rot",
            urdf_with_link("    <inertial><origin xyz=\"0.1 0 0\" rpy=\"0 0 1.5707963267948966\"/>"
                           "<mass value=\"10\"/><inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" "
                           "iyy=\"0.9\" iyz=\"0\" izz=\"1.0\"/></inertial>\n" +
                           kCollision));
  const BoatModel m = load_boat_model(p);
  EXPECT_TRUE(m.inertia_kgm2.isApprox(Eigen::Vector3d(0.9, 0.25, 1.0), 1e-9));
  EXPECT_TRUE(m.com_m.isApprox(Eigen::Vector3d(0.1, 0, 0)));
}

TEST(ModelErrors, InertiaRotatedOffTheBodyAxes) {
  const std::string p = model(
      "inertia_rpy", urdf_with_link("    <inertial>\n"
                                    "      <origin rpy=\"0 0 0.3\"/>\n"
                                    "      <mass value=\"10\"/>\n"
                                    "      <inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"0.9\" "
                                    "iyz=\"0\" izz=\"1.0\"/>\n"
                                    "    </inertial>\n" +
                                    kCollision));
  const std::string e = load_error(p);
  EXPECT_EQ(e.substr(0, e.find('(')),
            "builtin:test/inertia_rpy/boat.urdf:7:7: error: inertia tensor has products of inertia "
            "in the body frame ");
  EXPECT_NE(e.find("(ixy=-0.183509, ixz=0, iyz=0)"), std::string::npos) << e;  // (Ixx - Iyy) s c
}

TEST(ModelErrors, ExtensionElementWithoutSidecar) {
  const std::string p = model("extnoattr",
                              "<robot name=\"t\">\n"
                              "  <flotilla/>\n"
                              "  <flotilla sidecar=\"boat.yaml\"/>\n"
                              "  <link name=\"base\">\n" +
                                  kInertial + kCollision + "  </link>\n</robot>\n");
  EXPECT_EQ(load_error(p),
            "builtin:test/extnoattr/boat.urdf:3:3: error: more than one <flotilla> element\n"
            "builtin:test/extnoattr/boat.urdf:2:3: error: <flotilla> needs a sidecar=\"FILE.yaml\" "
            "attribute");
}

TEST(ModelErrors, NoCollision) {
  const std::string p = model("nocollision", urdf_with_link(kInertial));
  EXPECT_EQ(load_error(p),
            "builtin:test/nocollision/boat.urdf:3:3: error: link 'base' has no <collision>\n"
            "  hint: add a <collision> with a <box> of the hull's size");
}

TEST(ModelErrors, MissingMeshFile) {
  const std::string p = model(
      "nomesh", urdf_with_link(kInertial +
                               "    <visual>\n"
                               "      <geometry><mesh filename=\"meshes/hull.obj\"/></geometry>\n"
                               "    </visual>\n" +
                               kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/nomesh/boat.urdf:6:23: error: mesh file 'meshes/hull.obj' not found\n"
            "  hint: looked for 'builtin:test/nomesh/meshes/hull.obj'");
}

TEST(ModelErrors, UnreadableMesh) {
  add_builtin_file("badmesh/hull.stl",
                   "solid hull\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n");
  const std::string p =
      model("badmesh", urdf_with_link(kInertial +
                                      "    <visual>\n"
                                      "      <geometry><mesh filename=\"hull.stl\"/></geometry>\n"
                                      "    </visual>\n" +
                                      kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/badmesh/boat.urdf:6:23: error: cannot read mesh 'hull.stl': Cannot parse "
            "string \"?\" as a real number: does not start with digit or decimal point followed by "
            "digit.");
}

TEST(ModelErrors, UnsupportedMeshFormat) {
  const std::string p =
      model("meshfmt", urdf_with_link(kInertial +
                                      "    <visual>\n"
                                      "      <geometry><mesh filename=\"hull.blend\"/></geometry>\n"
                                      "    </visual>\n" +
                                      kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/meshfmt/boat.urdf:6:23: error: unsupported mesh format 'hull.blend'\n"
            "  hint: use one of .obj, .stl, .ply, .dae, .gltf, .glb");
}

TEST(ModelErrors, PackageUrl) {
  const std::string p =
      model("package", urdf_with_link(kInertial +
                                      "    <visual>\n"
                                      "      <geometry><mesh filename=\"package://boat/hull.obj\"/>"
                                      "</geometry>\n"
                                      "    </visual>\n" +
                                      kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/package/boat.urdf:6:23: error: package:// mesh paths are not supported "
            "('package://boat/hull.obj')\n"
            "  hint: write the path relative to the URDF file, e.g. filename=\"meshes/hull.obj\"");
}

TEST(ModelErrors, MeshWithoutTriangles) {
  add_builtin_file("points/cloud.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n");
  const std::string p =
      model("points", urdf_with_link(kInertial +
                                     "    <visual>\n"
                                     "      <geometry><mesh filename=\"cloud.obj\"/></geometry>\n"
                                     "    </visual>\n" +
                                     kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/points/boat.urdf:6:23: error: cannot read mesh 'cloud.obj': No meshes "
            "remaining");
}

TEST(ModelErrors, UrdfdomRejectsBadNumbers) {
  const std::string p =
      model("urdfdom", urdf_with_link(kInertial +
                                      "    <visual><origin xyz=\"0 zero 0\"/>"
                                      "<geometry><box size=\"1 1 1\"/></geometry></visual>\n" +
                                      kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/urdfdom/boat.urdf:3:3: error: urdfdom rejected the URDF: Unable to parse "
            "component [zero] to a double (while parsing a vector value); Could not parse visual "
            "element for Link [base]");
}

TEST(ModelErrors, UrdfdomPrintsNothing) {
  const std::string p = model("quiet", urdf_with_link(kInertial +
                                                      "    <visual><origin rpy=\"a b c\"/>"
                                                      "<geometry><box size=\"1 1 1\"/></geometry>"
                                                      "</visual>\n" +
                                                      kCollision));
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const std::string e = load_error(p);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out + err, "");
  EXPECT_EQ(e.rfind("builtin:test/quiet/boat.urdf:3:3: error: urdfdom rejected the URDF: ", 0), 0u)
      << e;
}

TEST(ModelErrors, AllProblemsReportedTogether) {
  add_builtin_file("several/boat.yaml", "hull:\n  lenth_m: 1.0\n");
  const std::string p = add_builtin_file(
      "several/boat.urdf",
      urdf_with_link("    <inertial>\n"
                     "      <mass value=\"-1\"/>\n"
                     "      <inertia ixx=\"0.25\" ixy=\"0\" ixz=\"0\" iyy=\"0.9\" iyz=\"0\" "
                     "izz=\"1.0\"/>\n"
                     "    </inertial>\n" +
                     kCollision));
  EXPECT_EQ(load_error(p),
            "builtin:test/several/boat.urdf:5:13: error: mass must be > 0 kg, got -1\n"
            "builtin:test/several/boat.yaml:2:3: error: unknown key 'lenth_m' in hull\n"
            "  hint: did you mean 'length_m'?");
}

}  // namespace
}  // namespace flotilla::model
