#pragma once
// `swarm test --junit FILE`: the JUnit XML report (one <testsuite>, one <testcase> per scenario file, as
// Jenkins, GitLab and junitparser read it), well-formed UTF-8 whatever the file names and messages hold,
// and the file it goes to: checked before anything runs, written under a private temporary name
// beside it (created with O_EXCL) and renamed over it once whole.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace swarmsim::cli {

enum class Outcome { pass, fail, skipped, error };

struct JunitCase {
  std::string file, name;   // the scenario file as given, the scenario's name
  Outcome outcome = Outcome::error;
  std::string message;      // why it failed, was skipped or is an error
  std::string detail;       // one line per check ("ok     ..." / "FAILED ...")
  double time_s = 0.0;
};

// `raw` as XML character data (`attribute`: inside a "..." attribute value): markup characters as
// entities; a byte that is not part of valid UTF-8 and a character XML 1.0 does not allow (controls
// but tab and newline, U+FFFE, U+FFFF) as the visible text \xHH (each byte); tab and newline as
// character references in an attribute (an XML reader would turn them into spaces).
std::string xml_text(std::string_view raw, bool attribute);

// swarm.<backend>.<the file's directory as given, each / a .> (no directory: swarm.<backend>).
std::string junit_classname(const std::string& backend, const std::string& file);

std::string junit_xml(const std::vector<JunitCase>& cases, const std::string& backend, double total_s);

// The report's file, made when the command line is read: a bad target is a bad command line (exit 3)
// found before any scenario runs. The temporary file is removed unless commit() renamed it.
class JunitFile {
 public:
  // "" and the temporary file made, or why `target` cannot be the report (nothing made).
  std::string open(const std::filesystem::path& target);
  // Writes `text` whole and renames the temporary file to the target; "" or why not (the temporary removed).
  std::string commit(std::string_view text);
  ~JunitFile();
  bool is_open() const { return fd_ >= 0; }

 private:
  std::filesystem::path target_, tmp_;
  int fd_ = -1;
};

}  // namespace swarmsim::cli
