#include "fileio/desktop_folders.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>

#include "fileio/regular_file.h"
#include "text/printable.h"

namespace qv {
namespace {

std::string absolute_variable(const EnvironmentLookup& env, const char* name) {
  const char* value = env(name);
  return value && value[0] == '/' ? std::string(value) : std::string();
}

// A double-quoted shell word (backslash escapes the next character) and nothing after it but blanks.
bool unquote(std::string_view text, std::string* out) {
  if (text.empty() || text.front() != '"') return false;
  out->clear();
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return text.find_first_not_of(" \t\r", i + 1) == std::string_view::npos;
    if (c == '\\' && i + 1 < text.size()) {
      out->push_back(text[++i]);
      continue;
    }
    if (c == '`' || c == '\0') return false;  // command substitution, or a byte no path has
    out->push_back(c);
  }
  return false;
}

}  // namespace

EnvironmentLookup process_environment() {
  return [](const char* name) -> const char* { return std::getenv(name); };
}

std::string config_home(const EnvironmentLookup& env) {
  if (std::string xdg = absolute_variable(env, "XDG_CONFIG_HOME"); !xdg.empty()) return xdg;
  const std::string home = absolute_variable(env, "HOME");
  return home.empty() ? std::string() : home + "/.config";
}

std::string settings_folder(const EnvironmentLookup& env) {
  const std::string config = config_home(env);
  return config.empty() ? std::string() : config + "/quatview";
}

std::string pictures_dir_from_user_dirs(std::string_view user_dirs, const std::string& home) {
  constexpr std::string_view kKey = "XDG_PICTURES_DIR=";
  std::string found;
  while (!user_dirs.empty()) {
    const std::size_t end = user_dirs.find('\n');
    std::string_view line = user_dirs.substr(0, end);
    user_dirs = end == std::string_view::npos ? std::string_view() : user_dirs.substr(end + 1);
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos) continue;
    line.remove_prefix(start);
    if (line.substr(0, kKey.size()) != kKey) continue;
    std::string value;
    if (!unquote(line.substr(kKey.size()), &value)) continue;
    if (value.compare(0, 5, "$HOME") == 0 && (value.size() == 5 || value[5] == '/')) {
      if (home.empty()) continue;
      value = home + value.substr(5);
    }
    if (value.empty() || value.front() != '/') continue;
    while (value.size() > 1 && value.back() == '/') value.pop_back();
    found = value;
  }
  return found;
}

std::string default_pictures_folder(const EnvironmentLookup& env) {
  const std::string home = absolute_variable(env, "HOME");
  std::string pictures;
  if (const std::string config = config_home(env); !config.empty()) {
    if (Expected<std::string> text = read_bounded_file(config + "/user-dirs.dirs", 64 * 1024); text)
      pictures = pictures_dir_from_user_dirs(*text, home);
  }
  if (pictures.empty()) pictures = absolute_variable(env, "XDG_PICTURES_DIR");
  if (pictures.empty() && !home.empty()) pictures = home + "/Pictures";
  if (pictures.empty()) return {};
  return (pictures == "/" ? "" : pictures) + "/quatview";
}

Expected<void> make_folders(const std::string& path, mode_t mode) {
  if (path.empty()) return fail(ErrorKind::cannot_write, "no folder given");
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string part = path.substr(0, slash);
    struct stat info {};
    if (::stat(part.c_str(), &info) == 0) {
      if (!S_ISDIR(info.st_mode))
        return fail(ErrorKind::cannot_write, "cannot make folder " + quoted_printable(path) + ": " +
                                                 quoted_printable(part) + " is " + file_type_name(info.st_mode));
    } else if (::mkdir(part.c_str(), mode) != 0 && errno != EEXIST) {
      return fail(ErrorKind::cannot_write,
                  "cannot make folder " + quoted_printable(part) + ": " + std::string(std::strerror(errno)));
    }
    if (slash == std::string::npos) return {};
  }
}

}  // namespace qv
