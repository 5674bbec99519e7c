#pragma once
// The contact-event log: one CSV line per contact event, from first touch to separation.
// Format (docs/formats.md): kind,particle_i,species_i,particle_j,species_j,wall_part,
//   t_start_s,t_end_s,dA_sum_m2,A_max_m2,impact_speed_m_s,relative_speed_m_s
// kind is PW (particle-wall) or PP; particle_j and species_j are -1 for PW, wall_part is "-" for PP.
#include "dem/engine/engine.h"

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
    static const char* header();

private:
    std::ofstream out_;
    std::string path_;
    std::vector<std::string> species_;
    const engine::WallSet* walls_;
    long events_ = 0;
};

// Forwards every call to several observers, in order.
class ObserverList : public engine::EngineObserver {
public:
    void add(engine::EngineObserver* o) { list_.push_back(o); }
    void attach(const engine::Engine& e) override {
        for (auto* o : list_) o->attach(e);
    }
    void on_contact_end(const engine::ContactEventRecord& r) override {
        for (auto* o : list_) o->on_contact_end(r);
    }
    void on_area_increase(int i, int j, int w, double dA, const Eigen::Vector3d& n) override {
        for (auto* o : list_) o->on_area_increase(i, j, w, dA, n);
    }
    void on_insert(int s) override {
        for (auto* o : list_) o->on_insert(s);
    }
    void add_forces(std::vector<Eigen::Vector3d>& f) override {
        for (auto* o : list_) o->add_forces(f);
    }
    void on_exit(int s) override {
        for (auto* o : list_) o->on_exit(s);
    }

private:
    std::vector<engine::EngineObserver*> list_;
};

}  // namespace tribo::records
