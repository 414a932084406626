// What the fuzz harnesses share: the input as a file (the loaders read files, and name them
// in their errors), in a folder of tmpfs so that a fuzzer's millions of runs do not wear a
// disk. The folder also holds what inputs may name: the repository's deployment/traces and
// deployment/soak.yaml (a soak spec's `deployment: soak.yaml`).
#pragma once

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "runtime/config/yaml_reader.h"

namespace tether::fuzz {

inline const std::string& workdir() {
  static const std::string dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = "/dev/shm/tether-fuzz-" + std::to_string(getpid());
    fs::create_directories(d);
    const fs::path src = fs::path(TETHER_SOURCE_DIR) / "deployment";
    std::error_code ec;
    fs::create_directory_symlink(src / "traces", d / "traces", ec);
    fs::copy_file(src / "soak.yaml", d / "soak.yaml", fs::copy_options::overwrite_existing, ec);
    return d.string();
  }();
  return dir;
}

inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = workdir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Lines at the start of the input that begin with "#set " are --set overrides; the rest is the
// file. A fuzzer mutates both.
inline std::string split_sets(const std::uint8_t* data, std::size_t size,
                              std::vector<std::string>& sets) {
  std::string text(reinterpret_cast<const char*>(data), size);
  while (text.rfind("#set ", 0) == 0) {
    const std::size_t end = text.find('\n');
    sets.push_back(text.substr(5, end == std::string::npos ? std::string::npos : end - 5));
    text = end == std::string::npos ? "" : text.substr(end + 1);
  }
  return text;
}

// Runs load(path, sets) on the input as the file `name` with its --set lines. A
// DeploymentError is the loader's answer to a bad file; anything else escapes to the fuzzer.
template <class Load>
void load_as_file(const std::uint8_t* data, std::size_t size, const std::string& name,
                  Load&& load) {
  std::vector<std::string> sets;
  const std::string text = split_sets(data, size, sets);
  const std::string path =
      as_file(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), name);
  try {
    load(path, sets);
  } catch (const runtime::DeploymentError&) {
  }
  std::remove(path.c_str());
  // Building the graph names a logger per instance; a process loads once, a fuzzer millions
  // of times with made-up names, which would fill spdlog's registry.
  spdlog::drop_all();
}

}  // namespace tether::fuzz
