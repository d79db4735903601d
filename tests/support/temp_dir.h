// A unique temporary folder for one test, removed with its contents when the test is done.
#pragma once

#include <string>

namespace flotilla::test_support {

// A fresh folder under the system's temporary folder (mkdtemp: unique across processes and
// threads), removed with everything in it by the destructor.
class TempDir {
 public:
  // The folder's name starts with `prefix` (e.g. "flotilla-world"), which helps when one is left.
  explicit TempDir(const std::string& prefix = "flotilla-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // The folder, without a trailing '/'.
  const std::string& path() const { return path_; }
  // path()/name (the file need not exist).
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `text` to path()/name, creating the folders on the way, and returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

}  // namespace flotilla::test_support
