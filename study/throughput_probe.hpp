#pragma once
// The engine's throughput on this machine, measured by short runs of a
// reference specimen (docs/design.md section 7, "Cost of a plan"): what a
// plan's particle-timesteps are divided by to give its wall time. The
// figures belong to one build on one machine; study/throughput_cache.hpp
// keeps them so that a plan measures once per build.
#include <functional>

#include "engine/protocol/triaxial_spec.hpp"
#include "study/cost_model.hpp"

namespace triaxcal::study {

// The reference specimen: 1,000 spheres in a 20 x 40 mm cylinder with two
// lateral rings, the parameter table's material (E 100 MPa), grown over
// 1,000 steps, consolidated to 100 kPa and sheared for about 1,500 steps
// with 30 rows sampled; with rolling resistance, epsd2 at mu_r = 0.2.
// One thread, as a study runs each simulation (run.threads = 1: the engine
// then computes on the calling thread).
engine::TriaxialSpec throughput_probe_spec(bool rolling_resistance);

// Runs the probe with and without rolling resistance, each twice, keeping
// the faster of the two (the first may pay for a cold cache or a CPU still
// ramping its clock): growth from the packing's preparation, the dense
// phases from a run of the prepared packing. Timed in the thread's CPU
// seconds, so the figures are those of a free core, however busy the
// machine is while it measures; a plan's wall time then assumes a core per
// worker. About two seconds of one core.
// Throws engine::RunCancelled when `cancelled` turns true.
EngineThroughput measure_engine_throughput(const std::function<bool()>& cancelled = {});

}  // namespace triaxcal::study
