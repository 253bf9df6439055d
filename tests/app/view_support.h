// What the window tests share: temporary paths, running the binary (under Xvfb or with no display)
// and its exit code and stderr.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

inline std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pf_view_" + std::to_string(getpid()) + "_" + name)).string();
}

inline int shell(const std::string& cmd) {
  int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

// Runs the binary with `args` (under Xvfb unless `xvfb` is false): exit code and stderr.
struct BinaryRun {
  int code;
  std::string err;
};
inline BinaryRun run_binary(const std::string& args, const std::string& tag, bool xvfb = true) {
  const std::string err = tmp(tag + ".err");
  const std::string cmd = xvfb ? std::string("timeout 60 ") + XVFB_RUN + " -a " + PAPERFOLD_BIN + " " + args
                               : std::string("env -u DISPLAY -u WAYLAND_DISPLAY ") + PAPERFOLD_BIN + " " + args;
  const int code = shell(cmd + " 2>" + err);
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {code, text.str()};
}

}  // namespace
