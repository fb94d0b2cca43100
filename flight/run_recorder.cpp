#include "flight/run_recorder.h"

#include <cmath>
#include <functional>

#include "flight/run_tables.h"

namespace rocketsim::flight {

using dynamics::kRadToDeg;

RunRecorder::RunRecorder(const Scenario& s, ClosedLoop& loop, const RunOptions& options,
                         const std::string& id_line)
    : fdi_gyro_(loop.fdi_gyro()), fdi_accel_(loop.fdi_accel()) {
  const bool want_imu = loop.imu() && s.imu_csv, want_nav = loop.navigator() && s.navigation_csv;
  const std::string dir = options.out_dir + "/";
  if (options.write_files) {
    if (s.output.trajectory)
      traj_ = std::make_unique<output::CsvWriter>(dir + "trajectory.csv", TrajectoryColumns(), 512,
                                                  id_line);
    if (s.output.events)
      events_ = std::make_unique<output::EventWriter>(dir + "events.csv", id_line);
    if (s.output.kml)
      kml_ = std::make_unique<output::KmlWriter>(dir + "trajectory.kml", s.name, id_line);
    if (want_imu)
      imu_csv_ =
          std::make_unique<output::CsvWriter>(dir + "imu.csv", ImuColumns(*s.imu), 512, id_line);
    if (want_nav)
      nav_csv_ = std::make_unique<output::CsvWriter>(dir + "navigation.csv", NavigationColumns(),
                                                     512, id_line);
  }
  RunTables* t = options.tables;
  if (t == nullptr) return;
  const auto ticks = static_cast<std::size_t>(std::lround(s.duration_s * s.tick_rate_hz)) + 2;
  const auto rows = static_cast<std::size_t>(s.duration_s * s.output.trajectory_rate_hz) + 2;
  if (s.output.trajectory)
    traj_table_ =
        (t->trajectory = std::make_unique<output::ColumnTable>(TrajectoryColumns(), rows)).get();
  if (want_nav)
    nav_table_ =
        (t->navigation = std::make_unique<output::ColumnTable>(NavigationColumns(), rows)).get();
  if (want_imu)
    imu_table_ = (t->imu = std::make_unique<output::ColumnTable>(ImuColumns(*s.imu), ticks)).get();
  if (fdi_gyro_ && s.fdi_csv) {
    t->fdi_gyro = std::make_unique<output::ColumnTable>(fdi_gyro_->table().columns(), ticks);
    fdi_gyro_->table().AddSink(t->fdi_gyro.get());
  }
  if (fdi_accel_ && s.fdi_csv) {
    t->fdi_accel = std::make_unique<output::ColumnTable>(fdi_accel_->table().columns(), ticks);
    fdi_accel_->table().AddSink(t->fdi_accel.get());
  }
}

void RunRecorder::Record(const ClosedLoop& loop, const OrbitReport& orbit) {
  const dynamics::ModelOutputs& o = loop.outputs();
  if (traj_ || traj_table_) {
    TrajectoryRow(o, &row_);
    orbit.AppendColumns(o, &row_);
    if (traj_) traj_->Row(row_);
    if (traj_table_) traj_table_->Row(row_);
  }
  if (nav_csv_ || nav_table_) {
    NavigationRow(loop, &nav_row_);
    if (nav_csv_) nav_csv_->Row(nav_row_);
    if (nav_table_) nav_table_->Row(nav_row_);
  }
  if (kml_)
    kml_->Point(o.geodetic.lon_rad * kRadToDeg, o.geodetic.lat_rad * kRadToDeg, o.geodetic.alt_m);
}

void RunRecorder::RecordImu(const ClosedLoop& loop) {
  if (!imu_csv_ && !imu_table_) return;
  ImuRow(loop, &imu_row_);
  if (imu_csv_) imu_csv_->Row(imu_row_);
  if (imu_table_) imu_table_->Row(imu_row_);
}

void RunRecorder::Event(const dynamics::SimEvent& e) {
  if (events_) events_->Write(e.t_s, e.type, e.detail);
}

void RunRecorder::Close(bool* failed, std::string* reason) {
  const auto close = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const output::OutputError& e) {
      if (!*failed) *reason = e.what();
      *failed = true;
    }
  };
  if (traj_) close([&] { traj_->Flush(); });
  if (nav_csv_) close([&] { nav_csv_->Flush(); });
  if (imu_csv_) close([&] { imu_csv_->Flush(); });
  if (fdi_gyro_) close([&] { fdi_gyro_->table().Flush(); });
  if (fdi_accel_) close([&] { fdi_accel_->table().Flush(); });
  if (kml_) close([&] { kml_->Close(); });
}

}  // namespace rocketsim::flight
