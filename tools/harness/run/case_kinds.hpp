#pragma once
// The runners of each case.kind. A runner reads what it needs from the case's resolved tree,
// builds the model, runs it and fills a RunOutput (info.dt, steps, simulated_s are its job; the
// common provenance fields are filled by run_case).
#include <string>
#include <vector>

#include "tools/harness/run/run_case.hpp"

namespace ttdyn::harness {

using CaseRunner = RunOutput (*)(const LoadedCase&, const RunOptions&);
// Reads every key and builds the model (parameter checks, Δt stability check) without running.
using CaseValidator = void (*)(const LoadedCase&);

struct CaseKind {
  const char* name;
  const char* description;
  CaseRunner run;
  CaseValidator validate;
};

// Every known kind (defined in case_kinds.cpp — add a new kind there).
const std::vector<CaseKind>& case_kinds();

// The H0 smoke case: 2-DOF quarter vehicle on a rigid base (quarter_car_case.cpp).
RunOutput run_quarter_car_case(const LoadedCase& c, const RunOptions& opt);
void validate_quarter_car_case(const LoadedCase& c);

// A formation of N cars (VTM: one) on the profile contact, rigid / equivalent / flexible track
// (vehicle_case.cpp).
RunOutput run_vehicle_case(const LoadedCase& c, const RunOptions& opt);
void validate_vehicle_case(const LoadedCase& c);

}  // namespace ttdyn::harness
