// The environment the executables' start-up re-exec sets (apps/process_tuning.h): the allocator
// tunables appended to the user's, OMP_WAIT_POLICY=passive only when the user did not set it, and
// nothing once tuned (so the re-executed process does not exec again); the launcher's exec
// (exec_tuned) sets the same, and the `orbifold` launcher runs orbifold-cli with its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include "orbifold/apps/process_tuning.h"
#include "test_helpers.h"

using namespace orb;

namespace {
const EnvSetting* find(const std::vector<EnvSetting>& v, const std::string& name) {
  for (const auto& e : v)
    if (e.name == name) return &e;
  return nullptr;
}
}  // namespace

TEST(ProcessTuning, FreshProcessGetsTunablesAndPassiveOpenMPWaiting) {
  const std::vector<EnvSetting> s = tuned_environment(nullptr, nullptr);
  ASSERT_EQ(s.size(), 2u);
  const EnvSetting* t = find(s, "GLIBC_TUNABLES");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->value.rfind("glibc.malloc.hugetlb=1:", 0), 0u) << t->value;
  EXPECT_NE(t->value.find("glibc.malloc.trim_threshold="), std::string::npos);
  EXPECT_NE(t->value.find("glibc.malloc.arena_max=1"), std::string::npos);
  const EnvSetting* w = find(s, "OMP_WAIT_POLICY");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->value, "passive");
}

TEST(ProcessTuning, KeepsTheUsersWaitPolicyAndTunables) {
  const std::vector<EnvSetting> s = tuned_environment("glibc.malloc.arena_max=2", "active");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].name, "GLIBC_TUNABLES");
  EXPECT_EQ(s[0].value.rfind("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1", 0), 0u) << s[0].value;
  EXPECT_EQ(s[0].value.find("arena_max=1"), std::string::npos) << s[0].value;  // the user's arena count stands
  EXPECT_EQ(find(s, "OMP_WAIT_POLICY"), nullptr);
}

TEST(ProcessTuning, NothingToDoOnceTuned) {
  const std::vector<EnvSetting> fresh = tuned_environment(nullptr, nullptr);
  const EnvSetting* t = find(fresh, "GLIBC_TUNABLES");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(tuned_environment(t->value.c_str(), "passive").empty());
  EXPECT_TRUE(tuned_environment(t->value.c_str(), nullptr).empty());  // the user's own hugetlb choice stands
}

namespace {
/// Runs exec_tuned(program, {program, nullptr}) in a child with `env` set first (name=value; an
/// empty value unsets); returns the child's stdout and sets *rc to its exit code (or -1).
std::string exec_tuned_in_child(const char* program, const std::vector<EnvSetting>& env, int* rc) {
  int fd[2];
  if (::pipe(fd) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fd[1], 1);
    ::close(fd[0]);
    for (const EnvSetting& e : env) e.value.empty() ? ::unsetenv(e.name.c_str()) : ::setenv(e.name.c_str(), e.value.c_str(), 1);
    char* argv[] = {const_cast<char*>(program), nullptr};
    exec_tuned(program, argv);
    const bool restored = std::getenv("GLIBC_TUNABLES") == nullptr && std::getenv("OMP_WAIT_POLICY") == nullptr;
    ::_exit(errno == ENOENT && restored ? 41 : 42);  // exec failed: ENOENT, environment put back
  }
  ::close(fd[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
  ::close(fd[0]);
  int st = 0;
  ::waitpid(pid, &st, 0);
  *rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}
const std::vector<EnvSetting> kUntunedEnv = {{"GLIBC_TUNABLES", ""}, {"OMP_WAIT_POLICY", ""}, {"ORB_NO_ALLOCATOR_TUNING", ""}};
}  // namespace

TEST(ProcessTuning, ExecTunedStartsTheProgramInTheTunedEnvironment) {
  // The launcher's exec: the program sees exactly what tune_allocator's re-exec would have set.
  int rc = -1;
  const std::string out = exec_tuned_in_child("/usr/bin/env", kUntunedEnv, &rc);
  ASSERT_EQ(rc, 0) << out;
  for (const EnvSetting& e : tuned_environment(nullptr, nullptr))
    EXPECT_NE(("\n" + out).find("\n" + e.name + "=" + e.value + "\n"), std::string::npos) << e.name << " not set as tuned:\n" << out;
  // With ORB_NO_ALLOCATOR_TUNING the program starts in the environment as it was.
  std::vector<EnvSetting> off = kUntunedEnv;
  off.back().value = "1";
  const std::string plain = exec_tuned_in_child("/usr/bin/env", off, &rc);
  ASSERT_EQ(rc, 0) << plain;
  EXPECT_EQ(plain.find("GLIBC_TUNABLES="), std::string::npos) << plain;
  EXPECT_EQ(plain.find("OMP_WAIT_POLICY="), std::string::npos) << plain;
}

TEST(ProcessTuning, ExecTunedOfAMissingProgramReturnsWithTheEnvironmentPutBack) {
  int rc = -1;
  exec_tuned_in_child("/nonexistent-folder/orbifold-cli", kUntunedEnv, &rc);
  EXPECT_EQ(rc, 41) << "42: errno was not ENOENT or the tuned environment stayed set";
}

TEST(ProcessTuning, LauncherRunsTheProgramNextToItAndPassesItsExitCode) {
  // ORB_CLI is the launcher (build/bin/orbifold); orbifold-cli is the program beside it.
  const std::filesystem::path launcher = ORB_CLI;
  const std::filesystem::path program = launcher.parent_path() / "orbifold-cli";
  ASSERT_TRUE(std::filesystem::exists(program)) << program;
  const test::TempDir d("launcher");
  auto run = [&](const std::string& exe, const std::string& args, int* rc) {
    const std::string cmd = "'" + exe + "' " + args + " > '" + (d / "out.txt") + "' 2>&1";
    const int st = std::system(cmd.c_str());
    *rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream in(d / "out.txt");
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  int rc_l = -1, rc_p = -1;
  const std::string v = run(launcher.string(), "--version", &rc_l);
  EXPECT_EQ(rc_l, 0);
  EXPECT_EQ(v, run(program.string(), "--version", &rc_p));
  EXPECT_NE(v.find("0."), std::string::npos) << v;
  run(launcher.string(), "embed --no-such-option", &rc_l);
  run(program.string(), "embed --no-such-option", &rc_p);
  EXPECT_EQ(rc_l, 1);
  EXPECT_EQ(rc_l, rc_p);
  // A launcher without its program says so and exits 5 (internal error), naming what it looked for.
  std::filesystem::copy_file(launcher, d / "orbifold");
  std::filesystem::permissions(d / "orbifold", std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  const std::string alone = run((d / "orbifold"), "--version", &rc_l);
  EXPECT_EQ(rc_l, 5);
  EXPECT_NE(alone.find("orbifold-cli"), std::string::npos) << alone;
}
