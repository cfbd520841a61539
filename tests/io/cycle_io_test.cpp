// Unit tests for io/cycle_io.hpp and io/csv.hpp: every rejected file must
// give a data_error naming the file and, where there is one, the line.
#include <doctest/doctest.h>

#include <hevsim/core/cycle.hpp>
#include <hevsim/core/error.hpp>
#include <hevsim/io/csv.hpp>
#include <hevsim/io/cycle_io.hpp>

#include <string>

#include "support/test_support.hpp"

using hevsim::data_error;
using hevsim::drive_cycle;
using hevsim::io::cycle_options;
using hevsim::io::load_cycle;
using hevsim_test::contains;
using hevsim_test::data_error_message;

namespace {

// Writes `text` as <dir>/<file> in a fresh per-test directory and returns the
// message of the data_error that loading it throws ("" if none).
std::string load_error(const std::string& test, const std::string& file, const std::string& text,
                       const cycle_options& opt = {}) {
  const auto dir = hevsim_test::test_dir(test);
  const std::string path = hevsim_test::write_file(dir / file, text);
  return data_error_message([&] { (void)load_cycle(path, opt); });
}

}  // namespace

TEST_CASE("load_cycle: an empty file is rejected naming the file") {
  const std::string msg = load_error("io_empty", "empty.csv", "");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "empty.csv"));
  CHECK(contains(msg, "empty"));
}

TEST_CASE("load_cycle: a file of only comments and blank lines is rejected as empty") {
  const std::string msg = load_error("io_comments_only", "comments.csv", "# a comment\n\n   \n# another\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "comments.csv"));
}

TEST_CASE("load_cycle: a header without speed_mps is rejected naming the file and the column") {
  const std::string msg = load_error("io_no_speed", "nospeed.csv", "time_s,speed\n0,0\n1,1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "nospeed.csv"));
  CHECK(contains(msg, "speed_mps"));
}

TEST_CASE("load_cycle: a header without speed_mps is rejected naming the header line") {
  // Regression: the missing-column message once had no line number (the
  // reader did not keep the header's line). Here the header is line 1.
  const std::string msg = load_error("io_no_speed_line", "nospeed.csv", "time_s,speed\n0,0\n1,1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 1"));
}

TEST_CASE("load_cycle: a header without time_s is rejected") {
  const std::string msg = load_error("io_no_time", "notime.csv", "t,speed_mps\n0,0\n1,1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "time_s"));
}

TEST_CASE("load_cycle: a non-numeric field is rejected naming the file and line and column and text") {
  // Line 1 header, line 2 "0,0", line 3 "1,abc".
  const std::string msg = load_error("io_non_numeric", "text.csv", "time_s,speed_mps\n0,0\n1,abc\n2,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "text.csv"));
  CHECK(contains(msg, "line 3"));
  CHECK(contains(msg, "speed_mps"));
  CHECK(contains(msg, "abc"));
}

TEST_CASE("load_cycle: a number with trailing text is rejected") {
  const std::string msg = load_error("io_trailing", "trail.csv", "time_s,speed_mps\n0,0\n1,2.5x\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 3"));
  CHECK(contains(msg, "2.5x"));
}

TEST_CASE("load_cycle: a nan field is rejected naming the file and line") {
  const std::string msg = load_error("io_nan", "nan.csv", "time_s,speed_mps\n0,0\n1,1\n2,nan\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "nan.csv"));
  CHECK(contains(msg, "line 4"));  // header 1, rows on lines 2, 3, 4
}

TEST_CASE("load_cycle: an inf field is rejected naming the line") {
  const std::string msg = load_error("io_inf", "inf.csv", "time_s,speed_mps\n0,0\n1,inf\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 3"));
}

TEST_CASE("load_cycle: an empty field is rejected naming the line") {
  const std::string msg = load_error("io_empty_field", "blank.csv", "time_s,speed_mps\n0,0\n1,\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 3"));
}

TEST_CASE("load_cycle: a negative speed is rejected naming the file and line") {
  const std::string msg = load_error("io_negative", "neg.csv", "time_s,speed_mps\n0,0\n1,1\n2,-0.5\n3,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "neg.csv"));
  CHECK(contains(msg, "line 4"));  // t = 2 is the third row, line 4
  CHECK(contains(msg, "speed_mps"));
}

TEST_CASE("load_cycle: a time that goes backwards is rejected naming the file and line") {
  // Rows t = 0, 1, 2, 1.5 on lines 2..5: the step to 1.5 is negative.
  const std::string msg = load_error("io_backwards", "back.csv", "time_s,speed_mps\n0,0\n1,1\n2,2\n1.5,1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "back.csv"));
  CHECK(contains(msg, "line 5"));
  CHECK(contains(msg, "not increasing"));
}

TEST_CASE("load_cycle: a duplicated time is rejected naming the file and line") {
  // Rows t = 0, 1, 1, 2 on lines 2..5: line 4 repeats t = 1.
  const std::string msg = load_error("io_duplicate", "dup.csv", "time_s,speed_mps\n0,0\n1,1\n1,1\n2,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "dup.csv"));
  CHECK(contains(msg, "line 4"));
  CHECK(contains(msg, "not increasing"));
}

TEST_CASE("load_cycle: a duplicated second sample is rejected naming line 3") {
  // t = 0, 0: the first step is zero, line 3.
  const std::string msg = load_error("io_duplicate_first", "dup0.csv", "time_s,speed_mps\n0,0\n0,1\n1,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 3"));
}

TEST_CASE("load_cycle: a ragged row is rejected naming the file and line") {
  const std::string msg = load_error("io_ragged", "ragged.csv", "time_s,speed_mps\n0,0\n1,1,7\n2,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "ragged.csv"));
  CHECK(contains(msg, "line 3"));
  CHECK(contains(msg, "3 fields"));
  // A short row is ragged too.
  const std::string shortrow = load_error("io_ragged_short", "short.csv", "time_s,speed_mps\n0,0\n1\n");
  REQUIRE_FALSE(shortrow.empty());
  CHECK(contains(shortrow, "line 3"));
}

TEST_CASE("load_cycle: a non-uniform time step is rejected naming the file and line") {
  // Rows t = 0, 1, 2, 3.5, 4 on lines 2..6: t = 3.5 (line 5) is off the 1 s grid.
  const std::string msg =
      load_error("io_nonuniform", "nonuni.csv", "time_s,speed_mps\n0,0\n1,1\n2,2\n3.5,1\n4,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "nonuni.csv"));
  CHECK(contains(msg, "line 5"));
  CHECK(contains(msg, "not uniform"));
}

TEST_CASE("load_cycle: a time that does not start at 0 is rejected naming the file and line") {
  const std::string msg = load_error("io_start", "start.csv", "time_s,speed_mps\n1,0\n2,1\n3,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "start.csv"));
  CHECK(contains(msg, "line 2"));  // the first row
  CHECK(contains(msg, "start at 0"));
}

TEST_CASE("load_cycle: a key_on value of 2 is rejected naming the file and line") {
  const std::string msg =
      load_error("io_key2", "key.csv", "time_s,speed_mps,key_on\n0,0,1\n1,1,2\n2,0,1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "key.csv"));
  CHECK(contains(msg, "line 3"));
  CHECK(contains(msg, "key_on"));
}

TEST_CASE("load_cycle: a key_on value of 0.5 is rejected") {
  const std::string msg = load_error("io_key_half", "key.csv", "time_s,speed_mps,key_on\n0,0,1\n1,1,0.5\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 3"));
}

TEST_CASE("load_cycle: a single sample is rejected naming the file") {
  const std::string msg = load_error("io_single", "one.csv", "time_s,speed_mps\n0,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "one.csv"));
}

TEST_CASE("load_cycle: a duplicated header name is rejected naming the line") {
  const std::string msg = load_error("io_dup_header", "hdr.csv", "time_s,speed_mps,time_s\n0,0,0\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 1"));
}

TEST_CASE("load_cycle: a missing file is rejected naming the file") {
  const auto dir = hevsim_test::test_dir("io_missing");
  const std::string path = (dir / "does_not_exist.csv").string();
  const std::string msg = data_error_message([&] { (void)load_cycle(path); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "does_not_exist.csv"));
}

TEST_CASE("load_cycle: line numbers count comment and blank lines") {
  // Line 1 comment, 2 blank, 3 header, 4 "0,0", 5 "1,-1".
  const std::string msg =
      load_error("io_comment_lines", "comm.csv", "# a cycle\n\ntime_s,speed_mps\n0,0\n1,-1\n");
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "line 5"));
}

TEST_CASE("load_cycle: a valid file loads with its name and key-on and grade columns") {
  const auto dir = hevsim_test::test_dir("io_valid");
  const std::string path = hevsim_test::write_file(
      dir / "mycycle.csv",
      "# comment\ntime_s, speed_mps, key_on, grade\n0, 0, 0, 0\n1, 1.5, 1, 0.01\n2, 3, 1, -0.02\r\n3, 0, 1, 0\n");
  const drive_cycle c = load_cycle(path);
  CHECK(c.name == "mycycle");  // the file stem
  CHECK(c.dt_s == 1.0);
  REQUIRE(c.size() == 4);
  CHECK(c.speed_mps[1] == 1.5);
  CHECK(c.speed_mps[2] == 3.0);
  REQUIRE(c.key_on.size() == 4);
  CHECK_FALSE(c.key_is_on(0));
  CHECK(c.key_is_on(1));
  REQUIRE(c.grade.size() == 4);
  CHECK(c.grade_at(2) == -0.02);
  CHECK_FALSE(c.cold_start);
}

TEST_CASE("load_cycle: options set the name and the cold start") {
  const auto dir = hevsim_test::test_dir("io_options");
  const std::string path = hevsim_test::write_file(dir / "c.csv", "time_s,speed_mps\n0,0\n1,1\n2,0\n");
  cycle_options o;
  o.name = "renamed";
  o.cold_start = true;
  const drive_cycle c = load_cycle(path, o);
  CHECK(c.name == "renamed");
  CHECK(c.cold_start);
}

TEST_CASE("load_cycle: a key-on file of another length is rejected naming the key-on file") {
  const auto dir = hevsim_test::test_dir("io_keyfile_length");
  const std::string cyc = hevsim_test::write_file(dir / "c.csv", "time_s,speed_mps\n0,0\n1,1\n2,0\n");
  const std::string key = hevsim_test::write_file(dir / "k.csv", "time_s,key_on\n0,1\n1,1\n");
  cycle_options o;
  o.key_on_file = key;
  const std::string msg = data_error_message([&] { (void)load_cycle(cyc, o); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "k.csv"));
}

TEST_CASE("load_cycle: a key-on file on another time grid is rejected naming its line") {
  const auto dir = hevsim_test::test_dir("io_keyfile_grid");
  const std::string cyc = hevsim_test::write_file(dir / "c.csv", "time_s,speed_mps\n0,0\n1,1\n2,0\n");
  const std::string key = hevsim_test::write_file(dir / "k.csv", "time_s,key_on\n0,1\n1,1\n3,1\n");
  cycle_options o;
  o.key_on_file = key;
  const std::string msg = data_error_message([&] { (void)load_cycle(cyc, o); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "k.csv"));
  CHECK(contains(msg, "line 4"));  // t = 3 where the cycle has t = 2
}

TEST_CASE("load_cycle: a key-on file with a value of 2 is rejected naming its line") {
  const auto dir = hevsim_test::test_dir("io_keyfile_value");
  const std::string cyc = hevsim_test::write_file(dir / "c.csv", "time_s,speed_mps\n0,0\n1,1\n2,0\n");
  const std::string key = hevsim_test::write_file(dir / "k.csv", "time_s,key_on\n0,1\n1,2\n2,1\n");
  cycle_options o;
  o.key_on_file = key;
  const std::string msg = data_error_message([&] { (void)load_cycle(cyc, o); });
  REQUIRE_FALSE(msg.empty());
  CHECK(contains(msg, "k.csv"));
  CHECK(contains(msg, "line 3"));
}

TEST_CASE("load_cycle: a key_on column and a key-on file together are rejected") {
  const auto dir = hevsim_test::test_dir("io_keyfile_both");
  const std::string cyc = hevsim_test::write_file(dir / "c.csv", "time_s,speed_mps,key_on\n0,0,1\n1,1,1\n");
  const std::string key = hevsim_test::write_file(dir / "k.csv", "time_s,key_on\n0,1\n1,1\n");
  cycle_options o;
  o.key_on_file = key;
  CHECK_THROWS_AS((void)load_cycle(cyc, o), data_error);
}

TEST_CASE("read_csv: keeps the header and the rows and the line of each row") {
  const auto dir = hevsim_test::test_dir("io_read_csv");
  const std::string path = hevsim_test::write_file(dir / "t.csv", "# c\na,b\n\n1,2\n3,4.5\n");
  const hevsim::io::csv_table t = hevsim::io::read_csv(path);
  REQUIRE(t.header.size() == 2);
  CHECK(t.column("b") == 1);
  CHECK(t.column("z") == -1);
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[1][1] == 4.5);
  CHECK(t.line_of_row[0] == 4);  // comment 1, header 2, blank 3, first row 4
  CHECK(t.line_of_row[1] == 5);
}
