// CSV tables (series/*.csv) and the validation table (validation.csv, DESIGN §3).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace pfdem::io {

// A CSV file with a header row whose names carry units (t_s, y_m, v_m_s). Values are written
// with 10 significant digits; rows are flushed so a running series can be plotted.
class CsvWriter {
 public:
  CsvWriter() = default;
  // Opens for writing; with `append` keeps existing rows (restart) and writes no header.
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns,
            bool append = false);
  void row(const std::vector<double>& values);
  // Mixed row: strings written as given (quoted if they contain a comma).
  void row_text(const std::vector<std::string>& values);
  size_t columns() const { return columns_; }
  bool is_open() const { return out_.is_open(); }

 private:
  std::ofstream out_;
  size_t columns_ = 0;
};

// Restart support: drops the rows of a series whose first column (time) exceeds `t` as the
// series writes it — rows written after the checkpoint the run continues from; a row at t itself
// stays. No-op when the file does not exist.
void keep_rows_until(const std::filesystem::path& file, double t);

// Reads a CSV written by CsvWriter: header names and numeric rows (non-numeric cells → NaN).
struct CsvData {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Values of one column; throws std::out_of_range when absent.
  std::vector<double> column(const std::string& name) const;
};
CsvData read_csv(const std::filesystem::path& file);

enum class Status { pass, fail, info };

struct ValidationRow {
  std::string quantity;
  double value;
  double reference;
  std::string unit;
  double tolerance;    // a fraction of |reference| when `relative`, else in `unit`; NaN for INFO
  std::string source;  // thesis table/figure or paper
  Status status;
  bool relative = false;  // set by check_relative; written as a percentage ("5%")
};

// validation.csv: quantity,value,reference,unit,tolerance,source,status. Numbers have 10
// significant digits, NaN is `nan`, fields holding commas or quotes are quoted (RFC 4180).
class ValidationTable {
 public:
  // PASS when |value − reference| ≤ tolerance·|reference|.
  const ValidationRow& check_relative(const std::string& quantity, double value, double reference,
                                      double tolerance, const std::string& unit,
                                      const std::string& source);
  // PASS when |value − reference| ≤ tolerance.
  const ValidationRow& check_absolute(const std::string& quantity, double value, double reference,
                                      double tolerance, const std::string& unit,
                                      const std::string& source);
  // PASS when the condition holds (value compared with reference as the caller describes).
  const ValidationRow& check(const std::string& quantity, double value, double reference,
                             double tolerance, bool passed, const std::string& unit,
                             const std::string& source);
  // A reported number with no pass/fail (status INFO).
  const ValidationRow& info(const std::string& quantity, double value, double reference,
                            const std::string& unit, const std::string& source);
  void write(const std::filesystem::path& file) const;
  bool any_failed() const;
  const std::vector<ValidationRow>& rows() const { return rows_; }
  // Logs one line per row.
  void log_summary() const;

 private:
  std::vector<ValidationRow> rows_;
};

}  // namespace pfdem::io
