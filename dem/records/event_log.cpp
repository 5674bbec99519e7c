#include "dem/records/event_log.h"

#include <stdexcept>

namespace tribo::records {

namespace {
io::Table event_columns() {
    const io::Format e9 = io::spec_format("{:.9e}"), e6 = io::spec_format("{:.6e}");
    io::Table t;
    t.comment = "contact events: one line per contact from first touch to separation; SI units";
    for (const char* c : {"kind", "particle_i", "species_i", "particle_j", "species_j", "wall_part"}) t.columns.push_back(io::csv_column(c));
    for (const char* c : {"t_start_s", "t_end_s"}) t.columns.push_back(io::csv_column(c, e9));
    for (const char* c : {"dA_sum_m2", "A_max_m2", "impact_speed_m_s", "relative_speed_m_s"}) t.columns.push_back(io::csv_column(c, e6));
    return t;
}
}  // namespace

EventLog::EventLog(const std::string& path, std::vector<std::string> species_names, const engine::WallSet* walls)
    : out_(path), path_(path), species_(std::move(species_names)), walls_(walls), columns_(event_columns()) {
    if (!out_) throw std::runtime_error("cannot write the event log " + path);
    out_ << columns_.csv_rows().str();
}

void EventLog::on_contact_end(const engine::ContactEventRecord& r) {
    ++events_;
    out_ << columns_.csv_line({r.wall ? "PW" : "PP", r.particle_i, species_[r.species_i], r.particle_j,
                               r.species_j >= 0 ? species_[r.species_j] : "-",
                               r.wall ? walls_->part_name(r.wall_index, r.wall_part) : "-", r.t_start_s, r.t_end_s,
                               r.area_sum_m2, r.area_max_m2, r.impact_speed_m_s, r.relative_speed_m_s});
}

void EventLog::flush() {
    out_.flush();
    if (!out_) throw std::runtime_error("write failed for the event log " + path_);
}

}  // namespace tribo::records
