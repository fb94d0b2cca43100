#include "flight/alarm_level.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rocketsim::flight {

double PersistedLevel::Push(double s) {
  ring_[static_cast<std::size_t>(pos_)] = std::isnan(s) ? 0.0 : s;
  pos_ = (pos_ + 1) % n_;
  count_ = std::min(count_ + 1, n_);
  if (count_ < m_) return 0.0;
  if (m_ == 1 && n_ == 1) return ring_[0];
  std::array<double, 64> w;
  std::copy(ring_.begin(), ring_.begin() + count_, w.begin());
  // The m-th largest of the window.
  std::nth_element(w.begin(), w.begin() + (m_ - 1), w.begin() + count_, std::greater<>());
  return w[static_cast<std::size_t>(m_ - 1)];
}

double LevelRecord::Edge(int b) {
  return std::pow(10.0, kMinDecade + static_cast<double>(b) / kPerDecade);
}

void LevelRecord::Add(double level) {
  ++samples;
  peak = std::max(peak, level);
  if (bins.empty()) return;
  if (level < Edge(0)) {
    ++below;
    return;
  }
  int b = static_cast<int>(std::floor((std::log10(level) - kMinDecade) * kPerDecade));
  // Guard the rounding of log10 at an edge.
  if (b < kBins && level >= Edge(b + 1)) ++b;
  if (b > 0 && level < Edge(b)) --b;
  if (b >= kBins) {
    ++above;
    return;
  }
  ++bins[static_cast<std::size_t>(b)];
}

std::string LevelRecord::HistogramText() const {
  std::ostringstream out;
  const char* sep = "";
  if (below > 0) {
    out << "-1:" << below;
    sep = ";";
  }
  for (std::size_t b = 0; b < bins.size(); ++b) {
    if (bins[b] == 0) continue;
    out << sep << b << ':' << bins[b];
    sep = ";";
  }
  if (above > 0) out << sep << kBins << ':' << above;
  return out.str();
}

void LevelRecord::AddHistogramText(const std::string& text) {
  if (bins.empty()) bins.assign(kBins, 0);
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ';');) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("bad histogram cell '" + item + "'");
    const long b = std::stol(item.substr(0, colon)), n = std::stol(item.substr(colon + 1));
    if (b < -1 || b > kBins || n < 0)
      throw std::invalid_argument("bad histogram cell '" + item + "'");
    if (b == -1)
      below += n;
    else if (b == kBins)
      above += n;
    else
      bins[static_cast<std::size_t>(b)] += n;
    samples += n;
  }
}

}  // namespace rocketsim::flight
