#include "artis/io/labels.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/string.h"

namespace artis::io {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(Trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(Trim(field));
  return out;
}

[[noreturn]] void Fail(const std::string& path,
                       int line,
                       const std::string& what) {
  throw IoError(path + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                ": " + what);
}

int ParseFrame(const std::string& text,
               const std::string& field,
               const std::string& path,
               int line) {
  if (text.empty()) Fail(path, line, "field '" + field + "' is empty");
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v > INT_MAX || v < INT_MIN) {
    Fail(
        path,
        line,
        "field '" + field + "' = '" + text + "' is not an integer frame index");
  }
  if (v < 0)
    Fail(path, line, "field '" + field + "' = " + text + " is negative");
  return static_cast<int>(v);
}

std::string CsvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::vector<int> RunLabels::FrameActions(int num_frames) const {
  ARTIS_THROW_CHECK_GE(num_frames, 0);
  std::vector<int> out(num_frames, -1);
  for (const auto& s : segments) {
    for (int f = std::max(0, s.start); f <= s.end && f < num_frames; ++f)
      out[f] = s.action_id;
  }
  return out;
}

int RunLabels::EndFrame() const {
  int end = 0;
  for (const auto& s : segments) end = std::max(end, s.end + 1);
  return end;
}

std::vector<std::string> ReadActionList(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("Action list " + path + " is a directory, not a file");
  std::ifstream in(path);
  if (!in) throw IoError("Cannot read action list " + path);
  std::vector<std::string> actions;
  std::set<std::string> seen;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!seen.insert(t).second)
      Fail(path, lineno, "duplicate action '" + t + "'");
    actions.push_back(t);
  }
  if (actions.empty()) Fail(path, 0, "the action list is empty");
  return actions;
}

RunLabels ReadRunLabels(const std::string& path,
                        const std::vector<std::string>& actions,
                        int num_frames) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("Labels " + path + " is a directory, not a label file");
  std::ifstream in(path);
  if (!in) throw IoError("Cannot read labels " + path);
  RunLabels labels;
  labels.path = path;
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.size() >= 3 &&
        static_cast<unsigned char>(line[0]) == 0xEF) {
      line = line.substr(3);  // UTF-8 byte-order mark
    }
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = SplitCsv(t);
    const bool is_header = fields.size() == 3 && fields[0] == "action" &&
                           fields[1] == "start" && fields[2] == "end";
    if (!header_seen) {
      if (!is_header) {
        Fail(path,
             lineno,
             "expected the header 'action,start,end', got '" + t + "'");
      }
      header_seen = true;
      continue;
    }
    if (is_header) Fail(path, lineno, "duplicate header");
    if (fields.size() != 3) {
      Fail(path,
           lineno,
           "expected 3 fields (action,start,end), got " +
               std::to_string(fields.size()));
    }
    Segment s;
    s.action = fields[0];
    if (s.action.empty()) Fail(path, lineno, "field 'action' is empty");
    s.start = ParseFrame(fields[1], "start", path, lineno);
    s.end = ParseFrame(fields[2], "end", path, lineno);
    if (s.end < s.start) {
      Fail(path,
           lineno,
           "end = " + std::to_string(s.end) +
               " < start = " + std::to_string(s.start));
    }
    if (!actions.empty()) {
      const auto it = std::find(actions.begin(), actions.end(), s.action);
      if (it == actions.end())
        Fail(path, lineno, "unknown action '" + s.action + "'");
      s.action_id = static_cast<int>(it - actions.begin());
    }
    if (num_frames >= 0 && s.end >= num_frames) {
      Fail(path,
           lineno,
           "segment end = " + std::to_string(s.end) +
               " is past the last frame " + std::to_string(num_frames - 1));
    }
    labels.segments.push_back(s);
    // Remember the line for overlap messages.
    labels.segments.back().action_id = s.action_id;
  }
  if (!header_seen)
    Fail(path, 0, "empty label file (no 'action,start,end' header)");
  // Without an action list, ids follow first appearance.
  if (actions.empty()) {
    std::vector<std::string> names;
    for (auto& s : labels.segments) {
      auto it = std::find(names.begin(), names.end(), s.action);
      if (it == names.end()) {
        names.push_back(s.action);
        it = names.end() - 1;
      }
      s.action_id = static_cast<int>(it - names.begin());
    }
  }
  std::stable_sort(
      labels.segments.begin(),
      labels.segments.end(),
      [](const Segment& a, const Segment& b) { return a.start < b.start; });
  for (size_t i = 1; i < labels.segments.size(); ++i) {
    const auto& a = labels.segments[i - 1];
    const auto& b = labels.segments[i];
    if (b.start <= a.end) {
      Fail(path,
           0,
           "segments overlap: '" + a.action + "' [" + std::to_string(a.start) +
               ", " + std::to_string(a.end) + "] and '" + b.action + "' [" +
               std::to_string(b.start) + ", " + std::to_string(b.end) + "]");
    }
  }
  return labels;
}

void WriteRunLabels(const std::string& path, const RunLabels& labels) {
  std::ostringstream out;
  out << "action,start,end\n";
  for (const auto& s : labels.segments) {
    ARTIS_THROW_CHECK(s.start >= 0 && s.end >= s.start,
                      "WriteRunLabels: bad segment '"
                          << s.action << "' [" << s.start << ", " << s.end
                          << "]");
    out << CsvQuote(s.action) << "," << s.start << "," << s.end << "\n";
  }
  WriteStringAtomically(path, out.str());
}

RunLabels SegmentsFromFrameActions(const std::vector<int>& frame_actions,
                                   const std::vector<std::string>& actions) {
  RunLabels labels;
  for (int f = 0; f < static_cast<int>(frame_actions.size());) {
    const int a = frame_actions[f];
    int e = f;
    while (e + 1 < static_cast<int>(frame_actions.size()) &&
           frame_actions[e + 1] == a)
      ++e;
    if (a >= 0) {
      ARTIS_THROW_CHECK(a < static_cast<int>(actions.size()),
                        "SegmentsFromFrameActions: action id "
                            << a << " at frame " << f << " has no name");
      labels.segments.push_back({actions[a], f, e, a});
    }
    f = e + 1;
  }
  return labels;
}

}  // namespace artis::io
