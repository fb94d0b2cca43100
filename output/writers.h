// Streaming writers for run outputs (CsvWriter in csv_writer.h). Rows go to disk as they are
// produced through fixed buffers (memory does not grow with flight length); Flush() pushes
// them out, and the destructors close files cleanly so that whatever a run wrote before a
// failure is kept.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "output/csv_writer.h"

namespace rocketsim::output {

// events.csv: t_s,event,detail (one row per discrete event, flushed at once), after a
// "# " comment line when `comment` is not empty.
class EventWriter {
 public:
  explicit EventWriter(const std::string& path, const std::string& comment = "");
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;
  void Write(double t_s, const std::string& event, const std::string& detail);

 private:
  std::FILE* f_ = nullptr;
};

// A KML document with the trajectory as one absolute-altitude LineString for Google Earth;
// a non-empty `comment` goes into an XML comment after the declaration.
class KmlWriter {
 public:
  KmlWriter(const std::string& path, const std::string& name, const std::string& comment = "");
  ~KmlWriter();  // closes the document
  KmlWriter(const KmlWriter&) = delete;
  KmlWriter& operator=(const KmlWriter&) = delete;
  void Point(double lon_deg, double lat_deg, double alt_m);
  void Close();

 private:
  std::FILE* f_ = nullptr;
};

// A JSON file whose disk space is taken when it is created, so that it can still be written
// after the disk has filled up (a run's summary.json after a failed write). The text goes
// into path.tmp, which is then renamed to path; until Write() the reservation is path.tmp,
// removed again by the destructor.
class ReservedJsonFile {
 public:
  ReservedJsonFile(const std::string& path, std::size_t reserve_bytes);
  ~ReservedJsonFile();
  ReservedJsonFile(const ReservedJsonFile&) = delete;
  ReservedJsonFile& operator=(const ReservedJsonFile&) = delete;
  // Once; throws OutputError. The keys in first_keys (those present) come first, in that
  // order, the others after them in sorted order.
  void Write(const nlohmann::json& j, const std::vector<std::string>& first_keys = {});

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
};

// Writes JSON to path atomically (temporary file, then rename).
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

// Removes the files a run or `rocketsim plot` writes (trajectory.csv, summary.json,
// plots/trajectory.png, plots/fdi_*.png, ...) from dir, so that a run into a reused directory
// never leaves an earlier run's files beside its own. Other files are left alone (in plots/,
// only trajectory*.png and fdi_*.png go). Returns the names removed, relative to dir.
std::vector<std::string> RemoveRunFiles(const std::string& dir);

// Creates the directory (and parents). Throws OutputError.
void CreateDirectories(const std::string& dir);

}  // namespace rocketsim::output
