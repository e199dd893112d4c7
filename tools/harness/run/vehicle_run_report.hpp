#pragma once
// What a vehicle run reports besides its series: run.toml [diagnostics] (the contact's and the
// inter-car connections') and the static metrics of metrics.csv.
#include "model/system/channel_table.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/system/profile_wheelset_contact.hpp"
#include "model/system/train.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {

// run.toml [diagnostics]: how many wheel evaluations had two or more contact patches, and how
// often the conformal-contact clamp of the Hertz curvatures acted
// (patch evaluations, each wheel's each patch at each evaluation of the equations), the smallest
// B/A met before the clamp and when; 0 and no ratio when it never acted.
void add_contact_diagnostics(const system::ProfileWheelsetContact& contact, RunInfo& info);

// run.toml [diagnostics]: the energy balance of each inter-car connection k over the run
// (docs/model.md §5), from the train's ledgers (trapezoidal rule on the step evaluations): the
// work of its loads on the car bodies and on the frames' relative motion (curves), the energy its
// dampers dissipated, the change and the maximum of its stored elastic energy, the balance
// residual W_cars + W_frames + dissipated + ΔE (J, and over dissipated + max stored: the
// integrator's O(Δt²) error, ~1e−5 at Δt = 1e−4 s), the smallest damper dissipation (W, ≥ 0 for
// passive dampers), the dampers' rms stroke rates, the mean dissipated power and the diaphragm's
// mean and maximum stored energy.
void add_connection_energy_diagnostics(const system::Train& train, RunInfo& info);

// metrics.csv, the static state: wheel-load sum, weight, the contact's height offset and every
// wheel's load; with a moving track also the coupled solve's convergence, the rail deflection
// under every wheel and the step limit; with more than one car the largest inter-car load.
void add_static_metrics(const system::CoupledStaticResult& st, const system::CoupledStepLimit& lim,
                        const system::ProfileWheelsetContact& contact, int cars, bool moving_rails,
                        system::ChannelTable& metrics);

}  // namespace ttdyn::harness
