#include "uuvtrack/io/pose_csv.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack {

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

/// A field as written, shortened, with unprintable bytes shown as '?'.
std::string shown(std::string_view field) {
  std::string out;
  for (char c : field.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (field.size() > 40) out += "...";
  return "'" + out + "'";
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

constexpr std::string_view kColumnNames = "t, x, y, z, phi, theta, psi";

}  // namespace

PoseTable parse_pose_csv(const std::string& text, const std::string& origin) {
  // Column j of the file goes to slot[j]: -1 for t, else the DOF index.
  std::vector<int> slot;
  std::vector<std::string_view> names;
  PoseTable table;
  size_t header_line = 0;
  size_t line_number = 0;
  size_t previous_line = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = trim(std::string_view(text).substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = split(line);
    const auto where = [&](size_t j) {
      return fmt::format("{}:{}: column {}", origin, line_number, j + 1);
    };

    if (header_line == 0) {  // the header
      header_line = line_number;
      std::array<bool, kMaxDofs + 1> seen{};
      for (size_t j = 0; j < fields.size(); ++j) {
        int s = -2;
        if (fields[j] == "t") s = -1;
        for (int i = 0; i < kMaxDofs; ++i)
          if (fields[j] == kPoseNames[static_cast<size_t>(i)]) s = i;
        if (s == -2)
          throw InputError(fmt::format("{}: header {}: expected a column name among {}", where(j),
                                       shown(fields[j]), kColumnNames));
        if (seen[static_cast<size_t>(s + 1)])
          throw InputError(fmt::format("{}: header {}: expected each column name once", where(j),
                                       shown(fields[j])));
        seen[static_cast<size_t>(s + 1)] = true;
        slot.push_back(s);
        names.push_back(fields[j]);
      }
      if (!seen[0])
        throw InputError(fmt::format(
            "{}:{}: header: no column 't': expected the time column t (s) and pose columns "
            "among x, y, z, phi, theta, psi",
            origin, line_number));
      continue;
    }

    if (fields.size() != slot.size())
      throw InputError(fmt::format("{}:{}: {} fields: expected {}, one per header column", origin,
                                   line_number, fields.size(), slot.size()));
    double t = 0;
    Vec6 pose = Vec6::Zero();
    for (size_t j = 0; j < fields.size(); ++j) {
      const std::string_view f = fields[j];
      double v = 0;
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v))
        throw InputError(fmt::format("{} '{}': value {}: expected a finite number", where(j),
                                     names[j], shown(f)));
      if (slot[j] == -1)
        t = v;
      else
        pose[slot[j]] = v;
    }
    if (!table.times.empty() && !(t > table.times.back())) {
      size_t jt = 0;
      while (slot[jt] != -1) ++jt;
      throw InputError(fmt::format(
          "{} 't': value {}: expected a time after {:g} s (line {}): times strictly increasing",
          where(jt), shown(fields[jt]), table.times.back(), previous_line));
    }
    table.times.push_back(t);
    table.poses.push_back(pose);
    previous_line = line_number;
  }
  if (header_line == 0)
    throw InputError(fmt::format("{}: no header: expected a line naming the columns ({})", origin,
                                 kColumnNames));
  if (table.times.size() < 2)
    throw InputError(fmt::format("{}:{}: {} data row{}: expected at least 2 timed poses", origin,
                                 line_number, table.times.size(),
                                 table.times.size() == 1 ? "" : "s"));
  return table;
}

PoseTable read_pose_csv(const std::filesystem::path& path, const FileReader& reader) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: cannot read the pose CSV: it is a directory", name));
  const auto too_big = [&](std::uintmax_t size) {
    return InputError(fmt::format("{}: {} bytes: expected a pose CSV of at most {} bytes (16 MiB)",
                                  name, size, kMaxPoseCsvBytes));
  };
  // Refuse a huge file before reading it when the file system knows its size.
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxPoseCsvBytes) throw too_big(size);
  const std::optional<std::string> text = reader(path);
  if (!text)
    throw InputError(fmt::format(
        "{}: cannot read the pose CSV: {}", name,
        std::filesystem::exists(path, ec) ? "permission denied or unreadable" : "no such file"));
  if (text->size() > kMaxPoseCsvBytes) throw too_big(text->size());
  return parse_pose_csv(*text, name);
}

}  // namespace uuvtrack
