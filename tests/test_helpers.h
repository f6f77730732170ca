#pragma once
// Small helpers shared by every test executable (they need GoogleTest only, no orbifold layer).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace orb::test {

/// what() of the exception of type E thrown by f ("" and a test failure otherwise).
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception";
  return "";
}

/// A temporary folder named after the running test and the process (removed before and after);
/// created unless `create` is false (for tests of a tool that must create it itself).
class TempDir {
public:
  explicit TempDir(const std::string& prefix, bool create = true) {
    const auto* t = testing::UnitTest::GetInstance()->current_test_info();
    p_ = std::filesystem::temp_directory_path() /
         (prefix + "_" + std::to_string(::getpid()) + "_" + (t ? t->name() : "none"));
    std::filesystem::remove_all(p_);
    if (create) std::filesystem::create_directories(p_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(p_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return p_; }
  std::string operator/(const std::string& name) const { return (p_ / name).string(); }
  /// The names in the folder (any order).
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(p_)) out.push_back(e.path().filename().string());
    return out;
  }

private:
  std::filesystem::path p_;
};

/// s as one word for /bin/sh (in single quotes).
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

#ifdef ORB_CLI
/// Runs the built CLI with `args` (words already quoted), stdout to /dev/null and stderr to
/// err_file; returns its exit code (-1 if it did not exit) and, when err is given, its stderr.
inline int run_cli(const std::string& args, const std::string& err_file, std::string* err = nullptr) {
  const int st = std::system((shell_quote(ORB_CLI) + " " + args + " > /dev/null 2> " + shell_quote(err_file)).c_str());
  if (err) {
    std::ifstream in(err_file);
    std::stringstream s;
    s << in.rdbuf();
    *err = s.str();
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
#endif

}  // namespace orb::test
