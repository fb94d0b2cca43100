#include "output/writers.h"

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
std::string CsvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

EventWriter::EventWriter(const std::string& path) : f_(Open(path)) {
  std::fputs("t_s,event,detail\n", f_);
  std::fflush(f_);
}

EventWriter::~EventWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void EventWriter::Write(double t_s, const std::string& event, const std::string& detail) {
  std::fprintf(f_, "%.9g,%s,%s\n", t_s, CsvEscape(event).c_str(), CsvEscape(detail).c_str());
  std::fflush(f_);
}

KmlWriter::KmlWriter(const std::string& path, const std::string& name) : f_(Open(path)) {
  std::fprintf(f_,
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>%s</name>\n"
               "<Style id=\"track\"><LineStyle><color>ff0000ff</color><width>3</width></LineStyle>"
               "</Style>\n<Placemark>\n<name>%s trajectory</name>\n<styleUrl>#track</styleUrl>\n"
               "<LineString>\n<extrude>1</extrude>\n<tessellate>1</tessellate>\n"
               "<altitudeMode>absolute</altitudeMode>\n<coordinates>\n",
               name.c_str(), name.c_str());
}

KmlWriter::~KmlWriter() { Close(); }

void KmlWriter::Point(double lon_deg, double lat_deg, double alt_m) {
  std::fprintf(f_, "%.9f,%.9f,%.3f\n", lon_deg, lat_deg, alt_m);
}

void KmlWriter::Close() {
  if (f_ == nullptr) return;
  std::fputs("</coordinates>\n</LineString>\n</Placemark>\n</Document>\n</kml>\n", f_);
  std::fclose(f_);
  f_ = nullptr;
}

void WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw OutputError("cannot write '" + tmp + "'");
    out << j.dump(2) << '\n';
    if (!out) throw OutputError("write to '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw OutputError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

void CreateDirectories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create directory '" + dir + "': " + ec.message());
}

}  // namespace rocketsim::output
