#include "output/writers.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace rocketsim::output {

namespace {
std::FILE* Open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  std::setvbuf(f, nullptr, _IOFBF, 1 << 16);
  return f;
}
std::string XmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}
std::string CsvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

EventWriter::EventWriter(const std::string& path, const std::string& comment) : f_(Open(path)) {
  if (!comment.empty()) std::fprintf(f_, "# %s\n", comment.c_str());
  std::fputs("t_s,event,detail\n", f_);
  std::fflush(f_);
}

EventWriter::~EventWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void EventWriter::Write(double t_s, const std::string& event, const std::string& detail) {
  if (std::fprintf(f_, "%.9g,%s,%s\n", t_s, CsvEscape(event).c_str(), CsvEscape(detail).c_str()) <
          0 ||
      std::fflush(f_) != 0) {
    throw OutputError(std::string("write to events.csv failed: ") + std::strerror(errno));
  }
}

KmlWriter::KmlWriter(const std::string& path, const std::string& name, const std::string& comment)
    : f_(Open(path)) {
  std::fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", f_);
  // "--" cannot occur inside an XML comment; the run id line never holds it but a name might.
  std::string c = comment;
  for (std::size_t i; (i = c.find("--")) != std::string::npos;) c.replace(i, 2, "- -");
  if (!c.empty()) std::fprintf(f_, "<!-- %s -->\n", XmlEscape(c).c_str());
  std::fprintf(f_,
               "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>%s</name>\n"
               "<Style id=\"track\"><LineStyle><color>ff0000ff</color><width>3</width></LineStyle>"
               "</Style>\n<Placemark>\n<name>%s trajectory</name>\n<styleUrl>#track</styleUrl>\n"
               "<LineString>\n<extrude>1</extrude>\n<tessellate>1</tessellate>\n"
               "<altitudeMode>absolute</altitudeMode>\n<coordinates>\n",
               XmlEscape(name).c_str(), XmlEscape(name).c_str());
}

KmlWriter::~KmlWriter() {
  try {
    Close();
  } catch (const OutputError&) {  // NOLINT(bugprone-empty-catch): reported by Close() callers
  }
}

void KmlWriter::Point(double lon_deg, double lat_deg, double alt_m) {
  if (std::fprintf(f_, "%.9f,%.9f,%.3f\n", lon_deg, lat_deg, alt_m) < 0) {
    throw OutputError(std::string("write to trajectory.kml failed: ") + std::strerror(errno));
  }
}

void KmlWriter::Close() {
  if (f_ == nullptr) return;
  const bool ok =
      std::fputs("</coordinates>\n</LineString>\n</Placemark>\n</Document>\n</kml>\n", f_) >= 0;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed)
    throw OutputError(std::string("write to trajectory.kml failed: ") + std::strerror(errno));
}

ReservedJsonFile::ReservedJsonFile(const std::string& path, std::size_t reserve_bytes)
    : path_(path), tmp_(path + ".tmp"), f_(std::fopen(tmp_.c_str(), "w")) {
  if (f_ == nullptr) throw OutputError("cannot write '" + tmp_ + "': " + std::strerror(errno));
  const std::string spaces(4096, ' ');
  bool ok = true;
  for (std::size_t done = 0; done < reserve_bytes && ok; done += spaces.size()) {
    ok = std::fwrite(spaces.data(), 1, spaces.size(), f_) == spaces.size();
  }
  if (!ok || std::fflush(f_) != 0) {
    const std::string why = std::strerror(errno);
    std::fclose(f_);
    f_ = nullptr;
    std::remove(tmp_.c_str());
    throw OutputError("cannot reserve space for '" + path_ + "': " + why);
  }
}

ReservedJsonFile::~ReservedJsonFile() {
  if (f_ == nullptr) return;
  std::fclose(f_);
  std::remove(tmp_.c_str());
}

namespace {
std::string DumpWithKeysFirst(const nlohmann::json& j, const std::vector<std::string>& first) {
  constexpr auto kReplace = nlohmann::json::error_handler_t::replace;
  if (first.empty() || !j.is_object()) return j.dump(2, ' ', false, kReplace);
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  const auto put = [&](const std::string& k, const nlohmann::json& v) {
    o[k] = nlohmann::ordered_json::parse(v.dump(-1, ' ', false, kReplace));
  };
  for (const auto& k : first) {
    if (j.contains(k)) put(k, j.at(k));
  }
  for (const auto& [k, v] : j.items()) {
    if (std::find(first.begin(), first.end(), k) == first.end()) put(k, v);
  }
  return o.dump(2, ' ', false, kReplace);
}
}  // namespace

void ReservedJsonFile::Write(const nlohmann::json& j, const std::vector<std::string>& first_keys) {
  if (f_ == nullptr) throw OutputError("'" + path_ + "' was written already");
  const std::string text = DumpWithKeysFirst(j, first_keys) + "\n";
  // Over the reserved spaces from the start (no new blocks while the text fits), then cut.
  bool ok = std::fseek(f_, 0, SEEK_SET) == 0 &&
            std::fwrite(text.data(), 1, text.size(), f_) == text.size() && std::fflush(f_) == 0 &&
            ftruncate(fileno(f_), static_cast<off_t>(text.size())) == 0;
  const std::string why = ok ? "" : std::strerror(errno);
  ok = std::fclose(f_) == 0 && ok;
  f_ = nullptr;
  if (!ok) throw OutputError("write to '" + tmp_ + "' failed: " + why);
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw OutputError("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
}

void WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw OutputError("cannot write '" + tmp + "'");
    // Text that is not UTF-8 (a file path, say) is written with U+FFFD in its place rather
    // than failing the whole file.
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    if (!out) throw OutputError("write to '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw OutputError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

std::vector<std::string> RemoveRunFiles(const std::string& dir) {
  std::vector<std::string> files = {"trajectory.csv",   "events.csv",     "summary.json",
                                    "summary.json.tmp", "trajectory.kml", "navigation.csv",
                                    "imu.csv",          "fdi_gyro.csv",   "fdi_accel.csv"};
  // The plot scripts' figures: plots/trajectory*.png and plots/fdi_*.png.
  std::error_code ec;
  const std::filesystem::path plots = std::filesystem::path(dir) / "plots";
  if (std::filesystem::is_directory(plots, ec)) {
    std::vector<std::string> figures;
    for (const auto& e : std::filesystem::directory_iterator(plots, ec)) {
      const std::string n = e.path().filename().string();
      const bool png = n.size() > 4 && n.compare(n.size() - 4, 4, ".png") == 0;
      if (png && (n.rfind("trajectory", 0) == 0 || n.rfind("fdi_", 0) == 0))
        figures.push_back("plots/" + n);
    }
    std::sort(figures.begin(), figures.end());
    files.insert(files.end(), figures.begin(), figures.end());
  }
  std::vector<std::string> removed;
  for (const std::string& f : files) {
    const std::filesystem::path p = std::filesystem::path(dir) / f;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    if (!std::filesystem::remove(p, ec) || ec) {
      throw OutputError("cannot remove '" + p.string() +
                        "' left by an earlier run: " + ec.message());
    }
    removed.push_back(f);
  }
  return removed;
}

void CreateDirectories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create directory '" + dir + "': " + ec.message());
}

}  // namespace rocketsim::output
