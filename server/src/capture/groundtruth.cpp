#include "capture/groundtruth.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "core/check.h"

namespace smc::capture {
namespace {

constexpr std::array<std::string_view, kGroundTruthColumnsPerJoint> kJointSuffixes = {"u", "v", "x",
                                                                                      "y", "z", "visible"};

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return cells;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

// Parses one row's cells; every failure names the file, the line and the column.
class RowParser {
 public:
  RowParser(const std::string& where, const std::vector<std::string>& columns, std::vector<std::string_view> cells)
      : where_(where), columns_(columns), cells_(std::move(cells)) {}

  std::int64_t integer(std::size_t column, std::int64_t low, std::int64_t high) const {
    const std::string_view cell = cells_[column];
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (cell.empty() || error != std::errc() || end != cell.data() + cell.size()) {
      fail(column, "must be an integer");
    }
    if (value < low || value > high) {
      fail(column, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    return value;
  }

  double number(std::size_t column) const {
    const std::string_view cell = cells_[column];
    double value = 0.0;
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (cell.empty() || error != std::errc() || end != cell.data() + cell.size() || !std::isfinite(value)) {
      fail(column, "must be a finite number");
    }
    return value;
  }

  [[noreturn]] void fail(std::size_t column, const std::string& what) const {
    throw core::InputError(where_ + ": " + columns_[column] + " " + what + ", got \"" + std::string(cells_[column]) +
                           "\"");
  }

 private:
  const std::string& where_;
  const std::vector<std::string>& columns_;
  std::vector<std::string_view> cells_;
};

}  // namespace

std::vector<std::string> groundtruth_columns() {
  std::vector<std::string> columns = {"frame", "time_s", "person"};
  for (int j = 0; j < core::kJointCount; ++j) {
    const std::string name(core::name_of(static_cast<core::Keypoint>(j)));
    for (const std::string_view suffix : kJointSuffixes) columns.push_back(name + "_" + std::string(suffix));
  }
  return columns;
}

std::string groundtruth_header() {
  std::string header;
  for (const std::string& column : groundtruth_columns()) {
    if (!header.empty()) header += ',';
    header += column;
  }
  return header;
}

std::string format_groundtruth_row(const GroundTruthRow& row) {
  // snprintf with fixed formats: identical bytes for identical values, whatever the stream state.
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%lld,%.6f,%d", static_cast<long long>(row.frame), row.time_s, row.person);
  std::string line = buffer;
  for (const GroundTruthJoint& joint : row.joints) {
    std::snprintf(buffer, sizeof buffer, ",%.3f,%.3f,%.4f,%.4f,%.4f,%d", joint.pixel.x, joint.pixel.y,
                  joint.position_m.x, joint.position_m.y, joint.position_m.z, joint.visible ? 1 : 0);
    line += buffer;
  }
  return line;
}

GroundTruthWriter::GroundTruthWriter(const std::filesystem::path& path) : path_(path), out_(path) {
  if (!out_) throw core::InputError(path_.string() + ": cannot be written");
  out_ << groundtruth_header() << '\n';
}

void GroundTruthWriter::write(const GroundTruthRow& row) {
  SMC_CHECK(out_.is_open(), "write after finish");
  out_ << format_groundtruth_row(row) << '\n';
  ++rows_;
}

void GroundTruthWriter::finish() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool good = out_.good();
  out_.close();
  if (!good) throw core::InputError(path_.string() + ": writing failed");
}

std::vector<GroundTruthRow> load_groundtruth(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path.string() + ": ground truth file not found");
  const std::vector<std::string> columns = groundtruth_columns();
  std::string line;
  if (!std::getline(in, line)) throw core::InputError(path.string() + ":1: the header is missing (empty file)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string header = groundtruth_header();
  if (line != header) {
    const std::vector<std::string_view> got = split_cells(line);
    std::size_t column = 0;
    while (column < got.size() && column < columns.size() && got[column] == columns[column]) ++column;
    const std::string expected = column < columns.size() ? columns[column] : "end of line";
    std::string found = "end of line";
    if (column < got.size()) found = std::string("\"").append(got[column]).append("\"");
    throw core::InputError(path.string() + ":1: header column " + std::to_string(column + 1) + " must be " + expected +
                           ", got " + found);
  }
  std::vector<GroundTruthRow> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(line_number);
    std::vector<std::string_view> cells = split_cells(line);
    if (cells.size() < columns.size()) {
      throw core::InputError(where + ": " + columns[cells.size()] + " is missing (" + std::to_string(cells.size()) +
                             " of " + std::to_string(columns.size()) + " columns)");
    }
    if (cells.size() > columns.size()) {
      throw core::InputError(where + ": unexpected column " + std::to_string(columns.size() + 1) + " after " +
                             columns.back() + " (" + std::to_string(cells.size()) + " columns, expected " +
                             std::to_string(columns.size()) + ")");
    }
    const RowParser parser(where, columns, std::move(cells));
    GroundTruthRow row;
    row.frame = parser.integer(0, 0, std::int64_t{1} << 40);
    row.time_s = parser.number(1);
    row.person = static_cast<int>(parser.integer(2, 0, 1 << 20));
    if (!rows.empty() && row.frame < rows.back().frame) parser.fail(0, "must not decrease");
    for (std::size_t j = 0; j < row.joints.size(); ++j) {
      const std::size_t base = 3 + j * kGroundTruthColumnsPerJoint;
      GroundTruthJoint& joint = row.joints[j];
      joint.pixel = {parser.number(base), parser.number(base + 1)};
      joint.position_m = {parser.number(base + 2), parser.number(base + 3), parser.number(base + 4)};
      joint.visible = parser.integer(base + 5, 0, 1) == 1;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace smc::capture
