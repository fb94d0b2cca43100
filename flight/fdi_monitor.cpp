#include "flight/fdi_monitor.h"

namespace rocketsim::flight {

FdiMonitor::FdiMonitor(sensors::SensorKind kind, const fdi::ChannelConfig& config,
                       const std::vector<sensors::FaultSpec>& faults, const std::string& csv_path,
                       const std::string& csv_comment)
    : loop_(kind, config),
      table_(loop_.channel().n_sensors(), csv_path, csv_comment,
             config.analytic.mode != fdi::ModelResidualConfig::Mode::Off),
      scorer_(kind, loop_.channel().config(), faults) {}

const fdi::ChannelOutput& FdiMonitor::Update(double t_s, const sensors::VecN& z,
                                             const Eigen::Vector3d* regressor,
                                             std::vector<dynamics::SimEvent>* events,
                                             std::uint32_t fault_mask,
                                             const Eigen::Vector3d* model_prediction) {
  const FdiTick& tick = loop_.Update(t_s, z, regressor, events, model_prediction);
  scorer_.Observe(tick, fault_mask);
  table_.Row(tick, fault_mask);
  return *tick.out;
}

}  // namespace rocketsim::flight
