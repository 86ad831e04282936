#include "output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

namespace evtol::app {
namespace fs = std::filesystem;

namespace {

// ".<name>.<tag>-": built by appending, which also keeps GCC 12's -Wrestrict false positive on
// `"." + std::string` away.
std::string hidden_prefix(const fs::path& final_path, const char* tag) {
  std::string name(1, '.');
  name.append(final_path.filename().string()).append(1, '.').append(tag).append(1, '-');
  return name;
}

fs::path sibling(const fs::path& final_path, const char* tag) {
  return final_path.parent_path() / hidden_prefix(final_path, tag).append(std::to_string(::getpid()));
}

// Removes partial folders that runs killed before they could clean up left beside this one.
void remove_abandoned_partials(const fs::path& final_path) {
  const std::string prefix = hidden_prefix(final_path, "partial");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(final_path.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

OutputDir::OutputDir(fs::path final_path) : final_(fs::absolute(std::move(final_path)).lexically_normal()) {
  if (final_.filename().empty()) final_ = final_.parent_path();
  if (fs::exists(final_) && !fs::is_directory(final_)) {
    throw std::runtime_error(final_.string() + " exists and is not a folder");
  }
  fs::create_directories(final_.parent_path());
  if (fs::exists(final_)) spdlog::info("{} holds an earlier run's results: this run replaces them when it succeeds", final_.string());
  remove_abandoned_partials(final_);
  partial_ = sibling(final_, "partial");
  fs::remove_all(partial_);
  fs::create_directories(partial_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(partial_, ignored);
  }
}

fs::path OutputDir::file(const fs::path& relative) const {
  const fs::path p = partial_ / relative;
  fs::create_directories(p.parent_path());
  return p;
}

void OutputDir::commit() {
  const fs::path old = sibling(final_, "old");
  if (fs::exists(final_)) fs::rename(final_, old);
  fs::rename(partial_, final_);
  committed_ = true;
  std::error_code ignored;
  fs::remove_all(old, ignored);
}

}  // namespace evtol::app
