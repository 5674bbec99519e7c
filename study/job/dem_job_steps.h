#pragma once
// The steps of a DEM job shared by its two engines (dem_job.cpp, dem_job_liggghts.cpp): the time step,
// the exit charges, the records.
#include "dem/charging/near_field.h"
#include "dem/engine/contact_event.h"
#include "dem/records/vtu_writer.h"
#include "dem/run/charger_setup.h"
#include "input/material_library.h"
#include "io/result_folder.h"
#include "study/job/dem_job.h"
#include "study/job/dem_restart.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tribo::study::job_steps {

// The user's time step (checked against the default rule) or the rule's, into settings.dt_s.
void choose_time_step(const model::DemCase& c, const DemJobOptions& o, const run::ChargerModel& model,
                      engine::EngineSettings& settings, DemJobResult& result);
// The bulk and per-species exit charges of each channel into result.charges.
void collect_charges(const model::DemCase& c, const std::vector<std::string>& channel_names,
                     const std::function<double(int channel, int id)>& exit_charge, DemJobResult& result);
// The records of a run into its staged folder, then the folder put in place (result.folder).
// run.toml names the engine and the MPI ranks it ran on; for a run resumed from restart file
// `resumed` (else null), the command line that began it, resumed = true and the restart file.
void write_records(io::StagedDirectory& dir, const model::DemCase& c, const DemJobOptions& o,
                   const std::vector<std::string>& names, const std::vector<engine::ContactEventRecord>& events,
                   double dt_s, const std::string& engine_name, const Restart* resumed, DemJobResult& result);
charging::NearFieldSettings near_field_of(const model::DemCase& c);

// The VTU series of a result folder: vtk/particles_STEP.vtu and particles.pvd, rewritten whole
// after every snapshot, with the walls as STL beside them (baffle.stl, tube.stl).
std::function<void(const records::ParticleSnapshot&, long step)> vtu_series(const io::StagedDirectory& dir,
                                                                          const run::ChargerModel& model);

// The job on LIGGGHTS (dem_job_liggghts.cpp); refused with a clear error if not built with it.
DemJobResult run_liggghts_job(const model::DemCase& c, const DemJobOptions& o, const input::MaterialLibrary& lib,
                              const run::ChargerModel& model, double dt_s, DemJobResult result);

}  // namespace tribo::study::job_steps
