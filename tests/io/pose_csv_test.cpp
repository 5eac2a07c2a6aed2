// Pose CSV files: the columns a header names, and errors that name the file, line and column.

#include "uuvtrack/io/pose_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack {
namespace {

std::string pose_csv_error_of(const std::string& text) {
  try {
    parse_pose_csv(text, "path.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PoseCsv, ReadsTheNamedColumnsInAnyOrderAndZeroesTheRest) {
  const PoseTable table = parse_pose_csv(
      "# from the planner\r\n"
      "psi, t ,x,z\r\n"
      "\r\n"
      "0.5,0,1,2\r\n"
      "  3.5 , 1.5, -4e1 ,6\r\n"
      "# a comment between rows\n"
      "4,3,7,8",
      "path.csv");
  ASSERT_EQ(table.times.size(), 3u);
  EXPECT_EQ(table.times[1], 1.5);
  EXPECT_EQ(table.times[2], 3.0);
  EXPECT_EQ(table.poses[0], (Vec6() << 1, 0, 2, 0, 0, 0.5).finished());
  EXPECT_EQ(table.poses[1], (Vec6() << -40, 0, 6, 0, 0, 3.5).finished());
  EXPECT_EQ(table.poses[2], (Vec6() << 7, 0, 8, 0, 0, 4).finished());
}

TEST(PoseCsv, ReadsAllSevenColumns) {
  const PoseTable table =
      parse_pose_csv("t,x,y,z,phi,theta,psi\n0,1,2,3,4,5,6\n1,7,8,9,10,11,12\n", "path.csv");
  ASSERT_EQ(table.poses.size(), 2u);
  EXPECT_EQ(table.poses[1], (Vec6() << 7, 8, 9, 10, 11, 12).finished());
}

TEST(PoseCsv, BadNumbersNameTheLineAndColumn) {
  EXPECT_EQ(pose_csv_error_of("t,x,y\n0,1,2\n1,2,1.2.3\n"),
            "path.csv:3: column 3 'y': value '1.2.3': expected a finite number");
  EXPECT_EQ(pose_csv_error_of("t,x\n0,1\n\n1,\n"),
            "path.csv:4: column 2 'x': value '': expected a finite number");
  EXPECT_EQ(pose_csv_error_of("t,x\n0,inf\n1,2\n"),
            "path.csv:2: column 2 'x': value 'inf': expected a finite number");
  EXPECT_EQ(pose_csv_error_of("t,x\n0,nan\n1,2\n"),
            "path.csv:2: column 2 'x': value 'nan': expected a finite number");
  EXPECT_EQ(pose_csv_error_of("t,x\n0,1e999\n1,2\n"),
            "path.csv:2: column 2 'x': value '1e999': expected a finite number");
  EXPECT_EQ(pose_csv_error_of(std::string("t,x\n0,1\n1,2\x01") + "\n"),
            "path.csv:3: column 2 'x': value '2?': expected a finite number");
}

TEST(PoseCsv, TimesMustIncreaseStrictly) {
  EXPECT_EQ(pose_csv_error_of("x,t\n0,0\n1,2\n# skipped\n2,2\n"),
            "path.csv:5: column 2 't': value '2': expected a time after 2 s (line 3): times "
            "strictly increasing");
  EXPECT_EQ(pose_csv_error_of("t\n0\n-1\n"),
            "path.csv:3: column 1 't': value '-1': expected a time after 0 s (line 2): times "
            "strictly increasing");
}

TEST(PoseCsv, RowsMustMatchTheHeader) {
  EXPECT_EQ(pose_csv_error_of("t,x,y\n0,1,2\n1,2\n"),
            "path.csv:3: 2 fields: expected 3, one per header column");
  EXPECT_EQ(pose_csv_error_of("t,x,y\n0,1,2,3\n"),
            "path.csv:2: 4 fields: expected 3, one per header column");
}

TEST(PoseCsv, HeaderNamesKnownColumnsOnceIncludingT) {
  EXPECT_EQ(pose_csv_error_of("t,x,yaw\n"),
            "path.csv:1: column 3: header 'yaw': expected a column name among t, x, y, z, phi, "
            "theta, psi");
  EXPECT_EQ(pose_csv_error_of("\n# c\nt,x,x\n"),
            "path.csv:3: column 3: header 'x': expected each column name once");
  EXPECT_EQ(pose_csv_error_of("x,y\n1,2\n"),
            "path.csv:1: header: no column 't': expected the time column t (s) and pose columns "
            "among x, y, z, phi, theta, psi");
  EXPECT_EQ(pose_csv_error_of("0,1,2\n"),
            "path.csv:1: column 1: header '0': expected a column name among t, x, y, z, phi, "
            "theta, psi");
}

TEST(PoseCsv, NeedsAHeaderAndTwoRows) {
  EXPECT_EQ(pose_csv_error_of(""),
            "path.csv: no header: expected a line naming the columns (t, x, y, z, phi, theta, "
            "psi)");
  EXPECT_EQ(pose_csv_error_of("t,x\n"), "path.csv:1: 0 data rows: expected at least 2 timed poses");
  EXPECT_EQ(pose_csv_error_of("t,x\n0,1\n\n"), "path.csv:3: 1 data row: expected at least 2 timed poses");
}

TEST(PoseCsv, RefusesAFileOverTheSizeLimit) {
  const auto big = [](const std::filesystem::path&) -> std::optional<std::string> {
    return std::string(kMaxPoseCsvBytes + 1, '#');
  };
  try {
    read_pose_csv("in-memory.csv", big);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "in-memory.csv: 16777217 bytes: expected a pose CSV of at most 16777216 bytes (16 "
              "MiB)");
  }
  // On disk, the size is known before reading.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "uuvtrack_pose_csv_test_big.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out.seekp(static_cast<std::streamoff>(kMaxPoseCsvBytes) + 10);
    out.put('\n');
  }
  bool read = false;
  const auto spy = [&](const std::filesystem::path&) -> std::optional<std::string> {
    read = true;
    return std::nullopt;
  };
  EXPECT_THROW(read_pose_csv(path, spy), InputError);
  EXPECT_FALSE(read);
  std::filesystem::remove(path);
}

TEST(PoseCsv, ReadsAFileAndNamesAMissingOne) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "uuvtrack_pose_csv_test.csv";
  {
    std::ofstream out(path);
    out << "t,z\n0,1\n2,3\n";
  }
  const PoseTable table = read_pose_csv(path);
  EXPECT_EQ(table.poses[1][kZ], 3.0);
  std::filesystem::remove(path);
  try {
    read_pose_csv(path);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot read the pose CSV: no such file");
  }
}

}  // namespace
}  // namespace uuvtrack
