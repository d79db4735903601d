// File access: builtin files and relative path resolution.
#include "engine/core/file_io.h"

#include <gtest/gtest.h>

#include "tests/support/source_paths.h"

namespace flotilla {
namespace {

TEST(FileIo, BuiltinFilesResolveRelativePaths) {
  register_builtin_file("models/x/x.urdf", "<robot/>");
  register_builtin_file("models/x/meshes/hull.obj", "v 0 0 0");
  const std::string urdf = "builtin:models/x/x.urdf";
  EXPECT_EQ(read_file(urdf).value(), "<robot/>");
  const std::string mesh = resolve_relative(urdf, "meshes/hull.obj");
  EXPECT_EQ(mesh, "builtin:models/x/meshes/hull.obj");
  EXPECT_TRUE(file_exists(mesh));
  EXPECT_EQ(resolve_relative("builtin:worlds/a.yaml", "../models/x/x.urdf"), urdf);
  EXPECT_FALSE(read_file("builtin:nope").has_value());
}

TEST(FileIo, RealFilesAndExtensions) {
  EXPECT_EQ(resolve_relative("/a/b/c.urdf", "m/h.obj"), "/a/b/m/h.obj");
  EXPECT_EQ(resolve_relative("/a/b/c.urdf", "/abs.obj"), "/abs.obj");
  EXPECT_EQ(file_extension("x/Hull.OBJ"), "obj");
  EXPECT_FALSE(read_file("/definitely/not/here").has_value());
  EXPECT_TRUE(read_file(test_support::source_path("/CMakeLists.txt")).has_value());
}

}  // namespace
}  // namespace flotilla
