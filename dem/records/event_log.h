#pragma once
// The contact-event log: one CSV line per contact event, from first touch to separation.
// Format (docs/formats.md): kind,particle_i,species_i,particle_j,species_j,wall_part,
//   t_start_s,t_end_s,dA_sum_m2,A_max_m2,impact_speed_m_s,relative_speed_m_s
// kind is PW (particle-wall) or PP; particle_j and species_j are -1 for PW, wall_part is "-" for PP.
#include "dem/engine/engine.h"
#include "io/table.h"

#include <fstream>
#include <string>
#include <vector>

namespace tribo::records {

class EventLog : public engine::EngineObserver {
public:
    // species_names: to print species by name; walls: for the part names.
    EventLog(const std::string& path, std::vector<std::string> species_names, const engine::WallSet* walls);
    void on_contact_end(const engine::ContactEventRecord& r) override;
    void flush();
    long events() const { return events_; }

private:
    std::ofstream out_;
    std::string path_;
    std::vector<std::string> species_;
    const engine::WallSet* walls_;
    io::Table columns_;  // the file's columns and their formats
    long events_ = 0;
};

}  // namespace tribo::records
