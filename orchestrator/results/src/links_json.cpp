#include "swarmsim/sim/links_json.hpp"

#include <stdexcept>
#include <string>

namespace swarmsim::sim {

LinksJson::LinksJson(nlohmann::json entries) : entries_(std::move(entries)) {
  if (!entries_.is_array()) throw std::invalid_argument("links: not a JSON array");
}

void LinksJson::push_back(nlohmann::json entry) {
  if (source_) throw std::logic_error("links: entries are made by their source");
  entries_.push_back(std::move(entry));
}

void LinksJson::for_each(const Visit& visit) const {
  if (source_) source_(visit);
  else
    for (const auto& e : entries_) visit(e);
}

nlohmann::json LinksJson::json() const {
  if (!source_) return entries_;
  nlohmann::json all = nlohmann::json::array();
  for_each([&](const nlohmann::json& e) { all.push_back(e); });
  return all;
}

void LinksJson::write(const std::function<void(std::string_view)>& out) const {
  // The layout of nlohmann's dump(2) of the array: each element dumped with indent 2 and shifted by
  // 2 (a dumped string never holds a raw newline).
  bool first = true;
  std::string shifted;
  auto entry = [&](std::string_view text) {
    shifted = first ? "[\n  " : ",\n  ";
    for (std::size_t at = 0; at < text.size();) {  // a line at a time
      const std::size_t nl = text.find('\n', at);
      if (nl == std::string_view::npos) {
        shifted.append(text.substr(at));
        break;
      }
      shifted.append(text.substr(at, nl + 1 - at)).append("  ");
      at = nl + 1;
    }
    out(shifted);
    first = false;
  };
  if (text_) {
    text_(entry);
  } else {
    std::string text;
    for_each([&](const nlohmann::json& e) {
      text = e.dump(2);
      entry(text);
    });
  }
  out(first ? "[]" : "\n]");
}

}  // namespace swarmsim::sim
