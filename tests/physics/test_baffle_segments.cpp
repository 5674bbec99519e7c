// A charger of several baffle segments in series (dem/geometry/baffle_stack.h) on our engine: a
// short run through two segments, and the case keys that declare them refused by name when bad.
#define BOOST_TEST_MODULE baffle_segments
#include <boost/test/unit_test.hpp>

#include "dem/charging/near_field.h"
#include "dem/engine/engine.h"
#include "dem/run/charger_run.h"
#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "input/toml_access.h"
#include "model/input_error.h"
#include "study/design/design_point.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

using namespace tribo;

namespace {
const std::string cases_dir = TRIBO_TEST_CASES_DIR;
}  // namespace

BOOST_AUTO_TEST_SUITE(segment_run)

// 30 PTFE spheres through two 270-degree segments, the lower turned by 90 degrees, 5 mm apart:
// the tube and its exit follow the lower segment, every particle inserted leaves through the
// bottom below it (none escapes), and none is ever inside either segment.
BOOST_AUTO_TEST_CASE(particles_pass_both_segments_and_leave) {
    model::DemCase c = input::load_dem_case(cases_dir + "/dem/ptfe-1.59-mechanics.toml");
    c.species[0].count = 30;
    c.seed = 5;
    c.charger.baffle_segments = 2;
    c.charger.segment_angle_deg = 90.0;
    c.charger.segment_gap_m = 5e-3;
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    BOOST_REQUIRE(m.walls.baffle);
    BOOST_TEST(m.walls.baffle->size() == 2);
    // The lower segment's bottom edge at -(H + g) = -50 mm, where the tube now ends (no length
    // below the baffle in this case); the same arithmetic in both, so equal to the last bit.
    BOOST_TEST(m.walls.baffle->z_bottom() == -(45e-3 + 5e-3));
    BOOST_TEST(m.z_exit == m.walls.baffle->z_bottom());
    BOOST_TEST(m.walls.tube->z_bottom() == m.z_exit);
    engine::EngineSettings s;
    s.dt_s = 2.3e-6;
    run::RunOptions o;
    o.seed = c.seed;
    long violations = 0, below_upper = 0;
    o.snapshot_every = 10;
    o.snapshot = [&](const engine::Engine& e) {
        const auto& p = e.particles();
        for (int slot : p.active_slots) {
            const auto q = m.walls.baffle->closest_point(p.motion[slot].position, 0.01);
            // Overlap with a segment stays a small fraction of r (0.1 r: the contact's overlaps
            // are ~1e-3 r, test_engine's bound).
            if (q.distance < m.walls.baffle->thickness() / 2 + 0.9 * p.radius[slot]) ++violations;
            if (p.motion[slot].position.z() < m.walls.baffle->z_offset(1) + 45e-3) ++below_upper;
        }
    };
    const run::RunResult r = run::run_charger(c, m, s, nullptr, o);
    BOOST_TEST_MESSAGE("two segments: " << r.steps << " steps, " << r.sim_time_s << " s simulated, " << r.wall_seconds
                                        << " s wall, " << r.exited << " of " << r.inserted << " left");
    BOOST_TEST(r.inserted == 30);
    BOOST_TEST(r.exited == r.inserted);  // all left through the bottom, below the lower segment ...
    BOOST_TEST(r.escaped == 0);          // ... none sideways or over the collar
    BOOST_TEST(!r.clogged);
    BOOST_TEST(violations == 0);
    BOOST_TEST(below_upper > 0);  // particles were seen in the lower segment's section
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(segment_near_field)

namespace {
geometry::BaffleStackParams two_segments() {
    geometry::BaffleStackParams p;
    p.segment.twist = 270.0 * std::numbers::pi / 180.0;
    p.segments = 2;
    p.segment_angle = 1.2;
    p.gap = 3e-3;
    return p;
}
}  // namespace

// Two centres 2 mm either side of the LOWER segment's face at its mid-height: that segment hides
// one from the other (Fig. 3), as the upper segment alone does not; a pair on one side is in view.
BOOST_AUTO_TEST_CASE(the_lower_segment_screens) {
    const geometry::BaffleStack stack(two_segments());
    const geometry::BaffleStack upper_only(two_segments().segment);
    const geometry::HelicoidBaffle& lower = stack.segment(1);
    const double z_local = 0.5 * lower.height(), z = stack.z_offset(1) + z_local;
    const Eigen::Vector3d u = lower.strip_direction(z_local), n = lower.face_normal(4e-3, z_local);
    const Eigen::Vector3d on = 4e-3 * u + Eigen::Vector3d(0.0, 0.0, z);
    const Eigen::Vector3d a = on + 2e-3 * n, b = on - 2e-3 * n;
    BOOST_TEST(charging::segment_crosses_baffle(stack, a, b));
    BOOST_TEST(!charging::segment_crosses_baffle(upper_only, a, b));
    BOOST_TEST(!charging::segment_crosses_baffle(stack, a, Eigen::Vector3d(a + 1e-3 * u)));
    // A pair across the upper segment's face is hidden by the stack as by the upper one alone.
    const geometry::HelicoidBaffle& top = stack.segment(0);
    const Eigen::Vector3d on_top = 4e-3 * top.strip_direction(0.02) + Eigen::Vector3d(0.0, 0.0, 0.02);
    const Eigen::Vector3d nt = top.face_normal(4e-3, 0.02);
    BOOST_TEST(charging::segment_crosses_baffle(stack, on_top + 2e-3 * nt, on_top - 2e-3 * nt));
}

// The image of a charge near the lower segment lies in that segment's face plane mirrored: the
// midpoint of charge and image is on the face (distance t/2 from the mid-surface) and the line
// between them is along the face normal there.
BOOST_AUTO_TEST_CASE(the_image_is_in_the_nearest_segments_face) {
    const geometry::BaffleStack stack(two_segments());
    const geometry::HelicoidBaffle& lower = stack.segment(1);
    const double z_local = 0.3 * lower.height();
    const Eigen::Vector3d n = lower.face_normal(-3e-3, z_local);
    const Eigen::Vector3d face = lower.point(-3e-3, z_local) + Eigen::Vector3d(0.0, 0.0, stack.z_offset(1)) +
                                 0.5 * lower.thickness() * n;
    const Eigen::Vector3d q = face + 1.5e-3 * n;
    const Eigen::Vector3d image = charging::baffle_image(stack, q);
    // 1e-12 m: reflection in the tangent plane at the exact closest point (rounding only).
    BOOST_TEST((0.5 * (q + image) - face).norm() <= 1e-12);
    BOOST_TEST((q - image - 3e-3 * n).norm() <= 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(segment_case_keys)

namespace {
// The key and value of the error a case body raises ("" when it loads).
std::pair<std::string, std::string> refusal(const std::string& charger) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "tribo_test_segments_case.toml";
    {
        std::ofstream out(path);
        out << "[case]\nname = \"t\"\nseed = 1\nmaterials = \"" << cases_dir << "/materials.toml\"\n"
            << "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 10\n[charger]\n" << charger;
    }
    try {
        input::load_dem_case(path.string());
    } catch (const InputError& e) {
        std::filesystem::remove(path);
        BOOST_TEST(e.source() == path.string());
        return {e.key(), e.value()};
    }
    std::filesystem::remove(path);
    return {"", ""};
}
}  // namespace

BOOST_AUTO_TEST_CASE(bad_segment_keys_are_refused_by_key_and_value) {
    using P = std::pair<std::string, std::string>;
    BOOST_TEST((refusal("baffle_segments = 0\n") == P{"charger.baffle_segments", "0"}));
    BOOST_TEST((refusal("baffle_segments = 11\n") == P{"charger.baffle_segments", "11"}));
    BOOST_TEST((refusal("baffle_segments = 2.5\n") == P{"charger.baffle_segments", "2.5"}));
    BOOST_TEST(refusal("segment_angle_deg = 400\n").first == "charger.segment_angle_deg");
    BOOST_TEST(refusal("segment_angle_deg = -1\n").first == "charger.segment_angle_deg");
    BOOST_TEST(refusal("segment_gap_mm = -2\n").first == "charger.segment_gap_mm");
    BOOST_TEST(refusal("baffle_segments = 3\nsegment_angle_deg = 120\nsegment_gap_mm = 4\n").first.empty());
}

// A design study's variables baffle_segments and segment_angle_deg set the case's charger.
BOOST_AUTO_TEST_CASE(design_variables_set_the_segments) {
    const model::DemCase base = input::load_dem_case(cases_dir + "/dem/ptfe-1.59-mechanics.toml");
    model::DesignSpec spec;
    spec.source_file = "design.toml";
    spec.variables = {{"baffle_segments", model::VariableKind::integer, 1.0, 10.0, {}},
                      {"segment_angle_deg", model::VariableKind::continuous, 0.0, 180.0, {}}};
    const model::DemCase c = study::case_at_point(base, spec, {{"baffle_segments", 3.0}, {"segment_angle_deg", 45.0}}, 9);
    BOOST_TEST(c.charger.baffle_segments == 3);
    BOOST_TEST(c.charger.segment_angle_deg == 45.0);
}

// The resolved case a run folder records (case.toml) carries the keys with their values.
BOOST_AUTO_TEST_CASE(resolved_case_records_the_segments) {
    model::DemCase c = input::load_dem_case(cases_dir + "/dem/ptfe-1.59-mechanics.toml");
    c.charger.baffle_segments = 3;
    c.charger.segment_angle_deg = 120.0;
    c.charger.segment_gap_m = 4e-3;
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "tribo_test_segments_resolved.toml";
    {
        std::ofstream out(path);
        out << input::resolved_toml(c);
    }
    const toml::value root = input::parse_toml_file(path.string()).root;
    std::filesystem::remove(path);
    const auto number = [&](const char* key) {  // a whole number is written without a decimal point
        const toml::value& v = toml::find(root, "charger", key);
        return v.is_integer() ? static_cast<double>(v.as_integer()) : v.as_floating();
    };
    BOOST_TEST(toml::find<int>(root, "charger", "baffle_segments") == 3);
    BOOST_TEST(number("segment_angle_deg") == 120.0);
    // m inside, mm in the file: one rounding (1e-15 relative).
    BOOST_TEST(std::abs(number("segment_gap_mm") - 4.0) <= 1e-15 * 4.0);
}

BOOST_AUTO_TEST_SUITE_END()
