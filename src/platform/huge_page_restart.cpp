#include "platform/huge_page_restart.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "fileio/regular_file.h"

namespace qv {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";

// argv of this process, from /proc (empty when /proc is not mounted).
std::vector<std::string> own_arguments() {
  const Expected<std::string> read = read_bounded_file("/proc/self/cmdline", 1 << 20);
  const std::string raw = read ? *read : std::string();
  std::vector<std::string> args;
  std::size_t start = 0;
  while (start < raw.size()) {
    const std::size_t end = raw.find('\0', start);
    args.push_back(raw.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return args;
}

}  // namespace

void restart_with_huge_pages(const std::vector<std::string>& command_args) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string current = tunables ? tunables : "";
  if (current.find(kTunable) != std::string::npos) return;
  const std::vector<std::string> args = own_arguments();
  if (args.size() != command_args.size() + 1 || !std::equal(command_args.begin(), command_args.end(), args.begin() + 1))
    return;
  const std::string value = (current.empty() ? "" : current + ":") + kTunable + "=1";
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv("/proc/self/exe", argv.data());
  // exec failed (no /proc, a sandbox): put the environment back and carry on without huge pages.
  if (tunables)
    ::setenv("GLIBC_TUNABLES", current.c_str(), 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace qv
