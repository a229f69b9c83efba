#include "junit_report.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <sstream>
#include <utility>

#include <fmt/format.h>

namespace swarmsim::cli {

namespace {

// Length of the valid UTF-8 sequence at s[i] (its code point in cp), or 0 if the bytes there are not one.
std::size_t utf8_at(std::string_view s, std::size_t i, char32_t& cp) {
  const auto byte = [&s](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i);
  std::size_t n = 1;
  char32_t least = 0;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F, least = 0x80;
  else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F, least = 0x800;
  else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07, least = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (cp < least || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;  // overlong, beyond Unicode, surrogate
  return n;
}

// The Char production of XML 1.0.
bool xml_char(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

void hex_bytes(std::string& o, std::string_view bytes) {
  static const char* hex = "0123456789abcdef";
  for (const char ch : bytes) {
    const auto b = static_cast<unsigned char>(ch);
    o += "\\x";
    o += hex[b >> 4];
    o += hex[b & 15];
  }
}

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

}  // namespace

std::string xml_text(std::string_view raw, bool attribute) {
  std::string o;
  o.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_at(raw, i, cp);
    if (n == 0) {  // not UTF-8: this byte, visibly
      hex_bytes(o, raw.substr(i, 1));
      ++i;
      continue;
    }
    if (!xml_char(cp) || cp == 0xD) hex_bytes(o, raw.substr(i, n));
    else if (cp == '&') o += "&amp;";
    else if (cp == '<') o += "&lt;";
    else if (cp == '>') o += "&gt;";
    else if (cp == '"') o += "&quot;";
    else if (cp == '\'') o += "&apos;";
    else if (attribute && cp == '\n') o += "&#10;";
    else if (attribute && cp == '\t') o += "&#9;";
    else o.append(raw.substr(i, n));
    i += n;
  }
  return o;
}

std::string junit_classname(const std::string& backend, const std::string& file) {
  std::string cls = "swarm." + backend;
  for (const std::filesystem::path& part : std::filesystem::path(file).parent_path()) {
    const std::string p = part.string();
    if (p.empty() || p == "/" || p == ".") continue;
    cls += "." + p;
  }
  return cls;
}

std::string junit_xml(const std::vector<JunitCase>& cases, const std::string& backend, double total_s) {
  const auto count = [&](Outcome o) {
    return std::count_if(cases.begin(), cases.end(), [o](const JunitCase& c) { return c.outcome == o; });
  };
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  const auto attr = [](std::string_view t) { return xml_text(t, true); };
  const auto text = [](std::string_view t) { return xml_text(t, false); };
  std::ostringstream x;
  const std::string totals = "tests=\"" + std::to_string(cases.size()) + "\" failures=\"" + std::to_string(count(Outcome::fail)) +
                             "\" errors=\"" + std::to_string(count(Outcome::error)) + "\" skipped=\"" +
                             std::to_string(count(Outcome::skipped)) + "\" time=\"" + seconds(total_s) + "\"";
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"swarm test\" " << totals << ">\n";
  x << "  <testsuite name=\"swarm test " << attr(backend) << "\" " << totals << " timestamp=\"" << stamp << "\">\n";
  for (const JunitCase& c : cases) {
    x << "    <testcase classname=\"" << attr(junit_classname(backend, c.file)) << "\" name=\"" << attr(c.name)
      << "\" file=\"" << attr(c.file) << "\" time=\"" << seconds(c.time_s) << "\">\n";
    switch (c.outcome) {
      case Outcome::pass: break;
      case Outcome::fail:
        x << "      <failure type=\"expectation\" message=\"" << attr(c.message) << "\">" << text(c.detail) << "</failure>\n";
        break;
      case Outcome::skipped: x << "      <skipped message=\"" << attr(c.message) << "\"/>\n"; break;
      case Outcome::error:
        x << "      <error type=\"run\" message=\"" << attr(c.message) << "\">" << text(c.message) << "</error>\n";
        break;
    }
    if (!c.detail.empty()) x << "      <system-out>" << text(c.detail) << "</system-out>\n";
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string JunitFile::open(const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (target.empty()) return "no file name (give the report's path, e.g. report.xml)";
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") return "names a directory, not a file";
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) return "is a directory (give a file in it, e.g. " + (target / "report.xml").string() + ")";
  if (fs::exists(st) && !fs::is_regular_file(st)) return "exists and is not a regular file";
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::exists(dir, ec)) return "its directory '" + dir.string() + "' does not exist";
  if (!fs::is_directory(dir, ec)) return "'" + dir.string() + "' is not a directory";
  // A name only this process has: O_EXCL (mkstemp) neither follows a link planted there nor shares a file.
  std::string tmp = (dir / ("." + name.substr(0, 200) + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);  // as a file the report's reader made (mkstemp makes it 0600)
  fd_ = fd;
  tmp_ = tmp;
  target_ = target;
  return "";
}

std::string JunitFile::commit(std::string_view text) {
  std::string why;
  for (std::size_t at = 0; at < text.size() && why.empty();) {
    const ssize_t n = ::write(fd_, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) why = std::string("writing failed: ") + std::strerror(errno);
    else at += static_cast<std::size_t>(n);
  }
  if (::close(std::exchange(fd_, -1)) != 0 && why.empty()) why = std::string("writing failed: ") + std::strerror(errno);
  if (why.empty() && ::rename(tmp_.c_str(), target_.c_str()) != 0) why = std::string("renaming failed: ") + std::strerror(errno);
  if (!why.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
  return why;
}

JunitFile::~JunitFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

}  // namespace swarmsim::cli
