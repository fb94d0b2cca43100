#include "montecarlo/campaign_windows.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

namespace {

// Window offsets within a million seconds of the onset (finite).
const input::Range kOffsetRange = input::Range::Closed(-1e6, 1e6);

bool ValidName(const std::string& s) {
  if (s.empty() || s.size() > 40) return false;
  for (const char ch : s) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

std::string Number(double v) { return CsvNumber(v); }

long Count(const std::string& text, const std::string& column) {
  long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 0) {
    throw std::runtime_error("column " + column + ": not a count: '" + text + "'");
  }
  return v;
}

constexpr const char* kSuffixes[4] = {"_n_raw", "_k_raw", "_n_comp", "_k_comp"};

}  // namespace

std::vector<CampaignSampleWindow> ReadSampleWindows(const input::Node& root) {
  std::vector<CampaignSampleWindow> out;
  const auto list = root.OptionalChild("per_sample_windows");
  if (!list) return out;
  if (!list->IsSequence() || list->size() == 0) {
    list->Fail("must be a non-empty list of windows {name, from_onset_s, to_onset_s}");
  }
  if (list->size() > kMaxSampleWindows) {
    list->Fail("at most " + std::to_string(kMaxSampleWindows) + " windows, found " +
               std::to_string(list->size()));
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const input::Node e = list->Element(i);
    if (!e.IsMap()) e.Fail("must be a map {name, from_onset_s, to_onset_s}");
    CampaignSampleWindow w;
    w.name = e.String("name");
    if (!ValidName(w.name)) {
      e.Child("name").Fail("must be 1 to 40 characters of a-z, 0-9 and _, found '" + w.name + "'");
    }
    for (const auto& o : out) {
      if (o.name == w.name)
        e.Child("name").Fail("window names must be unique: '" + w.name + "' repeats");
    }
    w.from_onset_s = e.Number("from_onset_s", kOffsetRange);
    w.to_onset_s = e.Number("to_onset_s", kOffsetRange);
    if (!(w.to_onset_s > w.from_onset_s)) {
      e.Child("to_onset_s")
          .Fail("must be greater than from_onset_s (" + Number(w.from_onset_s) + "), found " +
                Number(w.to_onset_s));
    }
    if (w.from_onset_s < 0.0 && w.to_onset_s > 0.0) {
      e.Fail(
          "a window lies wholly before the onset (to_onset_s <= 0) or wholly after it "
          "(from_onset_s >= 0): "
          "a faulty run counts false alarms before it and detections after it; split it in two");
    }
    e.Finish();
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<flight::FdiScorer::SampleWindow> SampleWindowTimes(const Campaign& c,
                                                               const RunDraw& d) {
  std::vector<flight::FdiScorer::SampleWindow> out;
  for (const auto& w : c.sample_windows)
    out.push_back({d.drawn_onset_s + w.from_onset_s, d.drawn_onset_s + w.to_onset_s});
  return out;
}

std::string SampleWindowColumns(const Campaign& c) {
  std::string out;
  for (const auto& w : c.sample_windows) {
    for (const char* s : kSuffixes) out.append(",w_").append(w.name).append(s);
  }
  return out;
}

flight::FdiScorer::SampleCounts RunWindowCounts(const Campaign& c, const RunDraw& d, std::size_t w,
                                                const flight::FdiScorer::CampaignFigures& gyro,
                                                const flight::FdiScorer::CampaignFigures& accel) {
  if (w >= gyro.windows.size() || w >= accel.windows.size())
    return {};  // the monitors had no windows
  if (d.fault && c.sample_windows[w].after_onset()) {
    return (d.spec.kind == sensors::SensorKind::Gyro ? gyro : accel).windows[w].faulty;
  }
  flight::FdiScorer::SampleCounts s = gyro.windows[w].fault_free;
  s += accel.windows[w].fault_free;
  return s;
}

std::string SampleWindowCells(const Campaign& c, const RunDraw& d,
                              const flight::FdiScorer::CampaignFigures& gyro,
                              const flight::FdiScorer::CampaignFigures& accel) {
  std::string out;
  for (std::size_t w = 0; w < c.sample_windows.size(); ++w) {
    const flight::FdiScorer::SampleCounts s = RunWindowCounts(c, d, w, gyro, accel);
    for (const long v : {s.n_raw, s.k_raw, s.n_comp, s.k_comp})
      out.append(",").append(std::to_string(v));
  }
  return out;
}

void SampleWindowTotals::Add(const Campaign& c, bool faulty_run,
                             const std::function<const std::string&(const std::string&)>& cell) {
  totals_.resize(c.sample_windows.size());
  for (std::size_t w = 0; w < c.sample_windows.size(); ++w) {
    long v[4];
    for (int i = 0; i < 4; ++i) {
      const std::string column = "w_" + c.sample_windows[w].name + kSuffixes[i];
      v[i] = Count(cell(column), column);
    }
    if (v[1] > v[0] || v[3] > v[2]) {
      throw std::runtime_error("window " + c.sample_windows[w].name +
                               ": more alarm samples than samples");
    }
    totals_[w][faulty_run ? 1 : 0] += flight::FdiScorer::SampleCounts{v[0], v[1], v[2], v[3]};
  }
}

std::vector<WindowFigures> SampleWindowTotals::Figures(const Campaign& c) const {
  std::vector<WindowFigures> out;
  for (std::size_t w = 0; w < c.sample_windows.size(); ++w) {
    const CampaignSampleWindow& sw = c.sample_windows[w];
    const auto t = w < totals_.size() ? totals_[w] : decltype(totals_)::value_type{};
    out.push_back({sw.name, sw.from_onset_s, sw.to_onset_s, sw.after_onset(),
                   Rate::Of(t[0].k_raw, t[0].n_raw), Rate::Of(t[0].k_comp, t[0].n_comp),
                   Rate::Of(t[1].k_raw, t[1].n_raw), Rate::Of(t[1].k_comp, t[1].n_comp)});
  }
  return out;
}

}  // namespace rocketsim::montecarlo
