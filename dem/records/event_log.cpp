#include "dem/records/event_log.h"

#include <fmt/format.h>

#include <stdexcept>

namespace tribo::records {

const char* EventLog::header() {
    return "kind,particle_i,species_i,particle_j,species_j,wall_part,t_start_s,t_end_s,dA_sum_m2,A_max_m2,"
           "impact_speed_m_s,relative_speed_m_s\n";
}

EventLog::EventLog(const std::string& path, std::vector<std::string> species_names, const engine::WallSet* walls)
    : out_(path), path_(path), species_(std::move(species_names)), walls_(walls) {
    if (!out_) throw std::runtime_error("cannot write the event log " + path);
    out_ << "# contact events: one line per contact from first touch to separation; SI units\n" << header();
}

void EventLog::on_contact_end(const engine::ContactEventRecord& r) {
    ++events_;
    out_ << fmt::format("{},{},{},{},{},{},{:.9e},{:.9e},{:.6e},{:.6e},{:.6e},{:.6e}\n", r.wall ? "PW" : "PP", r.particle_i,
                        species_[r.species_i], r.particle_j, r.species_j >= 0 ? species_[r.species_j] : "-",
                        r.wall ? walls_->part_name(r.wall_index, r.wall_part) : "-", r.t_start_s, r.t_end_s,
                        r.area_sum_m2, r.area_max_m2, r.impact_speed_m_s, r.relative_speed_m_s);
}

void EventLog::flush() {
    out_.flush();
    if (!out_) throw std::runtime_error("write failed for the event log " + path_);
}

}  // namespace tribo::records
