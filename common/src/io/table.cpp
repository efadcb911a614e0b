#include "pfdem/io/table.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "atomic_file.hpp"
#include "pfdem/core/errors.hpp"
#include "pfdem/core/log.hpp"

namespace pfdem::io {

namespace {

constexpr int kSignificantDigits = 10;  // DESIGN §3 series precision

// %.10g without the locale, and NaN always as "nan" (glibc would print "-nan" for some NaNs).
std::string number(double x) {
  if (std::isnan(x)) return "nan";
  char buf[32];
  return std::string(
      buf,
      std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, kSignificantDigits).ptr);
}

// RFC 4180 quoting, needed for thesis sources such as "Table 4.2, Fig. 4.10".
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string join(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += field(fields[i]);
  }
  return line;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

double parse(const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' ? x : std::numeric_limits<double>::quiet_NaN();
}

// Relative tolerances are written as a percentage so the file says which kind each row has.
std::string tolerance_text(const ValidationRow& r) {
  return r.relative ? number(100 * r.tolerance) + "%" : number(r.tolerance);
}

const char* status_name(Status s) {
  switch (s) {
    case Status::pass:
      return "PASS";
    case Status::fail:
      return "FAIL";
    case Status::info:
      return "INFO";
  }
  return "";
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns,
                     bool append)
    : columns_(columns.size()) {
  const bool keep = append && std::filesystem::exists(file) && std::filesystem::file_size(file) > 0;
  out_.open(file, keep ? std::ios::app : std::ios::trunc);
  if (!out_) throw RuntimeFailure("cannot write " + file.string());
  if (!keep) out_ << join(columns) << std::endl;
}

void CsvWriter::row(const std::vector<double>& values) {
  std::vector<std::string> text;
  text.reserve(values.size());
  for (double v : values) text.push_back(number(v));
  row_text(text);
}

void CsvWriter::row_text(const std::vector<std::string>& values) {
  if (values.size() != columns_)
    throw std::invalid_argument(
        format("CSV row has {} values for {} columns", values.size(), columns_));
  // endl flushes: a running series can be plotted, and a crash loses at most one row.
  out_ << join(values) << std::endl;
  if (!out_) throw RuntimeFailure("CSV write failed (disk full?)");
}

void keep_rows_until(const std::filesystem::path& file, double t) {
  std::ifstream in(file);
  if (!in) return;
  // Compared as written: a row stamped at the checkpoint's own time t may print above t (ten
  // significant digits round up by up to 5e-11 relative) and must stay.
  const double limit = parse(number(t));
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (header || parse(split(line).front()) <= limit) kept += line + "\n";
    header = false;
  }
  in.close();
  std::ofstream out(file, std::ios::trunc);
  out << kept;
  if (!out) throw RuntimeFailure("cannot rewrite " + file.string());
}

std::vector<double> CsvData::column(const std::string& name) const {
  for (size_t j = 0; j < columns.size(); ++j) {
    if (columns[j] != name) continue;
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows)
      out.push_back(j < r.size() ? r[j] : std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  throw std::out_of_range("no CSV column '" + name + "'");
}

CsvData read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw RuntimeFailure("cannot read " + file.string());
  CsvData data;
  std::string line;
  if (std::getline(in, line)) data.columns = split(line);
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    std::vector<double> row;
    for (const auto& f : split(line)) row.push_back(parse(f));
    data.rows.push_back(std::move(row));
  }
  return data;
}

const ValidationRow& ValidationTable::check_relative(const std::string& quantity, double value,
                                                     double reference, double tolerance,
                                                     const std::string& unit,
                                                     const std::string& source) {
  const bool passed = std::abs(value - reference) <= tolerance * std::abs(reference);
  rows_.push_back({quantity, value, reference, unit, tolerance, source,
                   passed ? Status::pass : Status::fail, true});
  return rows_.back();
}

const ValidationRow& ValidationTable::check_absolute(const std::string& quantity, double value,
                                                     double reference, double tolerance,
                                                     const std::string& unit,
                                                     const std::string& source) {
  const bool passed = std::abs(value - reference) <= tolerance;
  return check(quantity, value, reference, tolerance, passed, unit, source);
}

const ValidationRow& ValidationTable::check(const std::string& quantity, double value,
                                            double reference, double tolerance, bool passed,
                                            const std::string& unit, const std::string& source) {
  rows_.push_back({quantity, value, reference, unit, tolerance, source,
                   passed ? Status::pass : Status::fail, false});
  return rows_.back();
}

const ValidationRow& ValidationTable::info(const std::string& quantity, double value,
                                           double reference, const std::string& unit,
                                           const std::string& source) {
  rows_.push_back({quantity, value, reference, unit, std::numeric_limits<double>::quiet_NaN(),
                   source, Status::info, false});
  return rows_.back();
}

void ValidationTable::write(const std::filesystem::path& file) const {
  detail::write_atomically(file, [&](std::ostream& out) {
    out << "quantity,value,reference,unit,tolerance,source,status\n";
    for (const auto& r : rows_)
      out << join({r.quantity, number(r.value), number(r.reference), r.unit, tolerance_text(r),
                   r.source, status_name(r.status)})
          << '\n';
  });
}

bool ValidationTable::any_failed() const {
  for (const auto& r : rows_)
    if (r.status == Status::fail) return true;
  return false;
}

void ValidationTable::log_summary() const {
  size_t failed = 0;
  for (const auto& r : rows_) {
    const std::string tol = r.status == Status::info ? ""
                                                     : ", tolerance " + tolerance_text(r) +
                                                           (r.relative ? "" : " " + r.unit);
    const std::string line = format("{} {} = {} {} (reference {}{}; {})", status_name(r.status),
                                    r.quantity, r.value, r.unit, r.reference, tol, r.source);
    if (r.status == Status::fail) {
      ++failed;
      log::warn("{}", line);
    } else {
      log::info("{}", line);
    }
  }
  log::info("validation: {} rows, {} failed", rows_.size(), failed);
}

}  // namespace pfdem::io
