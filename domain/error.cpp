#include "domain/error.h"

namespace rcll::domain {

std::string format_location(const std::string& file, int line, int col, const std::string& key_path,
                            const std::string& message) {
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (col > 0) s += ":" + std::to_string(col);
  }
  s += ": ";
  if (!key_path.empty()) s += "key '" + key_path + "': ";
  return s + message;
}

}  // namespace rcll::domain
