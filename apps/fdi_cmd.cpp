#include "apps/fdi_cmd.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fdi/design.h"
#include "input/yaml_reader.h"
#include "output/writers.h"
#include "replay/replay.h"
#include "sensors/geometry.h"

namespace rocketsim::apps {

namespace {

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

fdi::MatN3 ReadAxes(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw BadInput(path +
                   ": cannot read (give 'dodecahedron' or a file of axes, one 'x y z' per line)");
  std::vector<Eigen::Vector3d> rows;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    for (char& c : line) c = c == ',' ? ' ' : c;
    std::istringstream ls(line);
    std::vector<double> v;
    for (std::string tok; ls >> tok;) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(tok, &used));
        if (used != tok.size()) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        throw BadInput(path + ":" + std::to_string(no) + ": '" + tok + "' is not a number");
      }
    }
    if (v.empty()) continue;
    if (v.size() != 3)
      throw BadInput(path + ":" + std::to_string(no) + ": an axis needs 3 numbers, found " +
                     std::to_string(v.size()));
    const Eigen::Vector3d a(v[0], v[1], v[2]);
    if (!a.allFinite() || !(a.norm() > 1e-9))
      throw BadInput(path + ":" + std::to_string(no) + ": the axis must be finite and non-zero");
    rows.push_back(a.normalized());
  }
  if (rows.size() < 4 || rows.size() > static_cast<std::size_t>(fdi::kMaxSensors)) {
    throw BadInput(path + ": needs 4 to " + std::to_string(fdi::kMaxSensors) + " axes, found " +
                   std::to_string(rows.size()));
  }
  fdi::MatN3 H(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i)
    H.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return H;
}

}  // namespace

int FdiDesign(const FdiDesignOptions& o) {
  std::vector<fdi::SetDesign> table;
  fdi::DesignInput in;
  try {
    in.H = o.axes == "dodecahedron" ? fdi::MatN3(sensors::DodecahedronAxes()) : ReadAxes(o.axes);
    if (o.sensors > 0) {
      if (o.sensors < 4 || o.sensors > in.H.rows()) {
        throw BadInput("--sensors " + std::to_string(o.sensors) + ": must be in [4, " +
                       std::to_string(in.H.rows()) + "] (the layout has " +
                       std::to_string(in.H.rows()) + " axes)");
      }
      in.H = fdi::MatN3(in.H.topRows(o.sensors));
    }
    in.noise_sigma = o.noise_sigma;
    in.pfa = o.pfa;
    in.pd = o.pd;
    in.max_isolations = o.max_isolations;
    in.mc_samples = o.samples;
    table = fdi::DesignTable(in);
  } catch (const std::exception& e) {
    std::cerr << "rocketsim: error: fdi design: " << e.what() << "\n";
    return 2;
  }
  nlohmann::ordered_json j;
  j["inputs"] = {
      {"axes", o.axes}, {"sensors", in.H.rows()}, {"noise_sigma", o.noise_sigma}, {"pfa", o.pfa},
      {"pd", o.pd},     {"mc_samples", o.samples}};
  j["sets"] = nlohmann::ordered_json::array();
  std::printf(
      "raw GLT on white noise, sigma %g per sample, pfa %g per sample, P_D %g per sample;\n"
      "min step in the unit of sigma; isolation probabilities by Monte Carlo (%d samples, "
      "+-%.3f)\n",
      o.noise_sigma, o.pfa, o.pd, o.samples, 1.0 / std::sqrt(static_cast<double>(o.samples)));
  for (const auto& s : table) {
    std::string set;
    for (int x : s.sensors) set += (set.empty() ? "" : ",") + std::to_string(x);
    std::printf(
        "\nsensors {%s}: dof %d, threshold %.4g; hardest pair to isolate %d-%d, |cos| %.3f\n",
        set.c_str(), s.dof, s.threshold, s.worst_i, s.worst_j, s.worst_cos);
    std::printf("  sensor  v'v     min_step    P(isolate)  P(detect and isolate)\n");
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& r : s.rows) {
      const bool iso = std::isfinite(r.p_isolate);
      if (iso) {
        std::printf("  %6d  %.4f  %-10.4g  %.3f       %.3f\n", r.sensor, r.vtv, r.min_step,
                    r.p_isolate, r.p_detect_isolate);
      } else {
        std::printf("  %6d  %.4f  %-10.4g  -           -   (4 sensors: detection only)\n", r.sensor,
                    r.vtv, r.min_step);
      }
      rows.push_back({{"sensor", r.sensor},
                      {"vtv", r.vtv},
                      {"min_step", r.min_step},
                      {"p_isolate",
                       iso ? nlohmann::ordered_json(r.p_isolate) : nlohmann::ordered_json(nullptr)},
                      {"p_detect_isolate", iso ? nlohmann::ordered_json(r.p_detect_isolate)
                                               : nlohmann::ordered_json(nullptr)}});
    }
    j["sets"].push_back({{"sensors", s.sensors},
                         {"dof", s.dof},
                         {"threshold", s.threshold},
                         {"worst_pair", {s.worst_i, s.worst_j}},
                         {"worst_abs_cos", s.worst_cos},
                         {"rows", rows}});
  }
  if (!o.json_path.empty()) {
    try {
      output::WriteJsonFile(o.json_path, nlohmann::json::parse(j.dump()));
    } catch (const std::exception& e) {
      std::cerr << "rocketsim: error: " << e.what() << "\n";
      return 3;
    }
  }
  return 0;
}

int FdiReplay(const FdiReplayOptions& o) {
  replay::ReplayConfig config;
  replay::ReplayData data;
  try {
    config = replay::LoadReplayConfig(o.config, o.sets);
    data = replay::ReadReplayData(o.data, config);
  } catch (const input::InputError& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // an IMU the sensor model refuses
    std::cerr << "rocketsim: error: " << o.config << ": " << e.what() << "\n";
    return 2;
  }
  replay::ReplayOptions opt;
  opt.out_dir = o.out_dir.empty() ? "runs/replay_" + config.name : o.out_dir;
  try {
    const replay::ReplayResult r = replay::RunReplay(config, data, opt);
    if (!r.ok) {
      std::cerr << "rocketsim: replay failed: " << r.reason << " (outputs kept in " << opt.out_dir
                << ")\n";
      return 3;
    }
    std::printf("replayed %ld samples of %s (%.6g s to %.6g s) with %s; outputs in %s\n",
                data.rows(), o.data.c_str(), data.t_s.front(), data.t_s.back(), config.name.c_str(),
                opt.out_dir.c_str());
    if (o.quiet) return 0;
    for (const auto& [name, ch] : r.summary["channels"].items()) {
      const auto& fin = r.summary["fdi"][name];
      std::printf(
          "  %s: %ld decision alarm samples of %ld, %zu alarms, %zu isolations; ends %s with %d "
          "trusted",
          name.c_str(), ch["alarm_samples"]["decision"].get<long>(), ch["samples"].get<long>(),
          ch["alarms"].size(), ch["isolations"].size(), fin["state"].get<std::string>().c_str(),
          fin["n_trusted"].get<int>());
      if (!fin["excluded_sensors"].empty())
        std::printf(" (excluded: %s)", fin["excluded_sensors"].dump().c_str());
      std::printf("\n");
    }
    for (const auto& c : data.ignored_columns) {
      if (&c == &data.ignored_columns.front()) std::printf("  ignored columns:");
      std::printf(" %s", c.c_str());
    }
    if (!data.ignored_columns.empty()) std::printf("\n");
    return 0;
  } catch (const output::OutputError& e) {
    std::cerr << "rocketsim: error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace rocketsim::apps
