// JSON text for files and messages.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace fj::core {

// j.dump(indent), except that bytes that are not UTF-8 (a file name from a file system in another
// encoding, say) become U+FFFD instead of an exception that would abort the write.
template <class Json>
std::string jsonText(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace fj::core
