#include "replay/data.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <string_view>

#include "input/yaml_reader.h"

namespace rocketsim::replay {

using input::InputError;

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(Trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// One channel's columns in the header: indices of sensors 1..n and of their fault flags.
struct ChannelColumns {
  std::vector<int> value, fault;  // -1: absent
};

ChannelColumns FindChannel(sensors::SensorKind kind, int n, SampleForm form,
                           const std::map<std::string, int>& index, const std::string& file,
                           int line) {
  const std::string ch = sensors::ToString(kind);
  const std::string axes_key = "imu." + ch + "_axes";
  const SampleForm other = form == SampleForm::Rate ? SampleForm::Increment : SampleForm::Rate;
  ChannelColumns c;
  int present = 0;
  for (int i = 1; i <= n; ++i) {
    const auto v = index.find(SensorColumn(kind, i, form));
    c.value.push_back(v == index.end() ? -1 : v->second);
    present += v != index.end();
    const auto f = index.find(FaultColumn(kind, i));
    c.fault.push_back(f == index.end() ? -1 : f->second);
  }
  // The same sensors in the other form: the configuration's `samples` is wrong.
  if (present == 0 && index.count(SensorColumn(kind, 1, other))) {
    throw InputError(file, line, SensorColumn(kind, 1, other),
                     std::string("the data gives ") +
                         (other == SampleForm::Rate ? "rates" : "increments") +
                         " but the configuration says samples: " +
                         (form == SampleForm::Rate ? "rate" : "increment") + " (expected " +
                         SensorColumn(kind, 1, form) + ")",
                     "column");
  }
  for (int i = 1; i <= n; ++i) {
    if (c.value[static_cast<std::size_t>(i - 1)] < 0) {
      throw InputError(file, line, SensorColumn(kind, i, form),
                       "missing: the configuration has " + std::to_string(n) + " " + ch +
                           " axes (" + axes_key + "), the data " + std::to_string(present) + " " +
                           ch + " columns",
                       "column");
    }
  }
  // More sensors in the data than axes in the configuration.
  for (const auto& [name, col] : index) {
    static const std::regex kSensor("(gyro|accel)_([0-9]+)_(rad_s|m_s2|rad|m_s|fault)");
    std::smatch m;
    if (!std::regex_match(name, m, kSensor) || m[1] != ch) continue;
    const std::string digits = m[2];
    int k = 0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (r.ec != std::errc() || k > n) {  // (too many digits for an int: beyond any n too)
      throw InputError(file, line, name,
                       "the configuration has " + std::to_string(n) + " " + ch + " axes (" +
                           axes_key + "), the data more " + ch + " columns",
                       "column");
    }
  }
  bool any_fault = false, all_fault = true;
  for (int f : c.fault) {
    any_fault = any_fault || f >= 0;
    all_fault = all_fault && f >= 0;
  }
  if (any_fault && !all_fault) {
    for (int i = 1; i <= n; ++i) {
      if (c.fault[static_cast<std::size_t>(i - 1)] < 0) {
        throw InputError(file, line, FaultColumn(kind, i),
                         "missing: give a fault column for every sensor or none", "column");
      }
    }
  }
  if (!any_fault) c.fault.clear();
  return c;
}

// A field as it can be shown in a message: printable ASCII as it is, other bytes as \xNN,
// at most 40 characters.
std::string Shown(std::string_view s) {
  std::string out;
  for (const char ch : s.substr(0, 40)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return s.size() > 40 ? out + "..." : out;
}

double ParseNumber(std::string_view s, const std::string& file, int line,
                   const std::string& column) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw InputError(file, line, column,
                     s.empty() ? std::string("missing sample (empty field)")
                               : "'" + Shown(s) + "' is not a number",
                     "column");
  }
  if (!std::isfinite(v))
    throw InputError(file, line, column, "non-finite sample '" + Shown(s) + "'", "column");
  return v;
}

}  // namespace

ReplayData ReadReplayData(const std::string& path, const ReplayConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot read the data file");
  ReplayData d;
  d.file = path;
  const double rate = config.imu.rate_hz, dt = 1.0 / rate;
  const double scale = config.samples == SampleForm::Increment ? rate : 1.0;  // increment -> rate
  std::string line;
  int line_no = 0, header_line = 0;
  std::vector<std::string> header;
  int t_col = -1;
  ChannelColumns gc, ac;
  for (ChannelData* c : {&d.gyro, &d.accel}) c->n = 0;
  if (config.gyro.enabled) d.gyro.n = static_cast<int>(config.imu.gyro_axes.rows());
  if (config.accel.enabled) d.accel.n = static_cast<int>(config.imu.accel_axes.rows());
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view sv = Trim(line);
    if (sv.empty() || sv.front() == '#') continue;
    const std::vector<std::string_view> fields = Split(sv);
    if (header.empty()) {
      header_line = line_no;
      std::map<std::string, int> index;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name(fields[i]);
        if (name.empty())
          throw InputError(path, line_no, "", "column " + std::to_string(i + 1) + " has no name");
        if (!index.emplace(name, static_cast<int>(i)).second) {
          throw InputError(path, line_no, name, "appears twice in the header", "column");
        }
        header.push_back(name);
      }
      const auto t = index.find("t_s");
      if (t == index.end())
        throw InputError(path, line_no, "t_s", "missing: the sample time in s", "column");
      t_col = t->second;
      if (d.gyro.n > 0)
        gc = FindChannel(sensors::SensorKind::Gyro, d.gyro.n, config.samples, index, path, line_no);
      if (d.accel.n > 0)
        ac = FindChannel(sensors::SensorKind::Accel, d.accel.n, config.samples, index, path,
                         line_no);
      d.gyro.has_fault_columns = !gc.fault.empty();
      d.accel.has_fault_columns = !ac.fault.empty();
      std::vector<bool> used(header.size(), false);
      used[static_cast<std::size_t>(t_col)] = true;
      for (const ChannelColumns* c : {&gc, &ac}) {
        for (int i : c->value) used[static_cast<std::size_t>(i)] = true;
        for (int i : c->fault) used[static_cast<std::size_t>(i)] = true;
      }
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (!used[i]) d.ignored_columns.push_back(header[i]);
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError(path, line_no, "",
                       "the row has " + std::to_string(fields.size()) +
                           " fields, the header (line " + std::to_string(header_line) + ") " +
                           std::to_string(header.size()));
    }
    const double t = ParseNumber(fields[static_cast<std::size_t>(t_col)], path, line_no, "t_s");
    if (!d.t_s.empty()) {
      const double prev = d.t_s.back();
      if (!(t > prev)) {
        throw InputError(path, line_no, "t_s",
                         "time must increase (" + Shown(fields[static_cast<std::size_t>(t_col)]) +
                             " after " + std::to_string(prev) + ")",
                         "column");
      }
      // The FDI assumes one sample per interval: a gap or another rate is refused.
      if (std::fabs((t - prev) * rate - 1.0) > 0.01) {
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "time step %.6g s where imu.rate_hz %.6g Hz gives %.6g s (within 1 %%): "
                      "samples missing, "
                      "or the data is at another rate",
                      t - prev, rate, dt);
        throw InputError(path, line_no, "t_s", msg, "column");
      }
    }
    d.t_s.push_back(t);
    for (auto [c, cols] : {std::pair{&d.gyro, &gc}, std::pair{&d.accel, &ac}}) {
      if (c->n == 0) continue;
      for (int i = 0; i < c->n; ++i) {
        const int col = cols->value[static_cast<std::size_t>(i)];
        c->z.push_back(scale * ParseNumber(fields[static_cast<std::size_t>(col)], path, line_no,
                                           header[static_cast<std::size_t>(col)]));
      }
      if (!cols->fault.empty()) {
        std::uint32_t mask = 0;
        for (int i = 0; i < c->n; ++i) {
          const int col = cols->fault[static_cast<std::size_t>(i)];
          const std::string_view f = fields[static_cast<std::size_t>(col)];
          if (f != "0" && f != "1") {
            throw InputError(path, line_no, header[static_cast<std::size_t>(col)],
                             "must be 0 or 1, not '" + Shown(f) + "'", "column");
          }
          if (f == "1") mask |= 1u << i;
        }
        c->fault_mask.push_back(mask);
      }
    }
  }
  if (header.empty())
    throw InputError(path, 0, "", "no header line (t_s and one column per sensor)");
  if (d.t_s.empty()) throw InputError(path, header_line, "", "no samples after the header");
  return d;
}

}  // namespace rocketsim::replay
