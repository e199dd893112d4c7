#pragma once
// The channel table of a vehicle run, in row order: t, s; car1 … carN with the car's own names
// (docs/model.md §3); with a moving track, the rail motion under every wheelset (numbered over
// the train: car k's wheelset j is ws 4(k−1)+j); then the inter-car connections k = 1 … N−1
// (between car k and car k+1).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/channel_recorder.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/system/train.hpp"
#include "model/vehicle/car_channels.hpp"

namespace ttdyn::harness {

class VehicleChannels {
 public:
  // floor_height: of the car-body floor above rail top (m), where the floor accelerations are
  // taken; x_static_train: the train's part of the static state, from which displacements count.
  VehicleChannels(const system::Train& train, const system::CoupledTrainTrack& sys,
                  bool moving_rails, double floor_height, Eigen::VectorXd x_static_train);
  // The columns' getters read this object's train and system: it stays where it was made.
  VehicleChannels(const VehicleChannels&) = delete;
  VehicleChannels& operator=(const VehicleChannels&) = delete;
  // Adds every channel to the recorder, in row order.
  void add_to(system::ChannelRecorder& rec) const;
  // Writes the row of the integrator's current state (rec.channels() values).
  void fill(const integrator::ZhaiExplicit& integ, double* row) const;

 private:
  // A channel outside the cars, its name, unit and value on one line.
  struct Column {
    std::string name, unit;
    system::Sampling sampling;
    std::function<double(const integrator::ZhaiExplicit&)> value;
  };
  void add_rail_columns();
  void add_connection_columns();

  const system::Train& train_;
  const system::CoupledTrainTrack& sys_;
  bool moving_rails_;
  Eigen::VectorXd x_static_train_;
  std::vector<Column> head_;             // t, s
  std::vector<vehicle::CarChannels> cars_;
  std::vector<Column> tail_;             // the rails under the wheels, the connections
};

}  // namespace ttdyn::harness
