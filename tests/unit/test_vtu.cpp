// dem/records/vtu_writer.h: a snapshot written as a binary .vtu reads back bit for bit through
// its own XML header (every array at the offset the header names, with the byte count VTK's
// UInt64 block header gives), and the .pvd lists the snapshots with their times.
#define BOOST_TEST_MODULE vtu
#include <boost/test/unit_test.hpp>

#include "dem/records/vtu_writer.h"

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

using namespace tribo::records;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// name -> (type, components, bytes of the block) as the file states them.
struct Block {
    std::string type;
    int components;
    std::string bytes;
};
std::map<std::string, Block> read_blocks(const std::string& file) {
    const std::size_t start = file.find("<AppendedData encoding=\"raw\">\n_");
    BOOST_REQUIRE(start != std::string::npos);
    const std::size_t base = start + std::strlen("<AppendedData encoding=\"raw\">\n_");
    const std::string header = file.substr(0, start);
    std::map<std::string, Block> out;
    const std::regex array(R"re(<DataArray type="(\w+)"(?: Name="(\w+)")?(?: NumberOfComponents="(\d+)")? format="appended" offset="(\d+)"/>)re");
    for (auto it = std::sregex_iterator(header.begin(), header.end(), array); it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        const std::size_t at = base + std::stoull(m[4]);
        std::uint64_t n = 0;
        std::memcpy(&n, file.data() + at, sizeof n);
        out[m[2].matched ? m[2].str() : "Points"] = {m[1], m[3].matched ? std::stoi(m[3]) : 1, file.substr(at + sizeof n, n)};
    }
    return out;
}
template <class T>
std::vector<T> values(const Block& b) {
    std::vector<T> v(b.bytes.size() / sizeof(T));
    std::memcpy(v.data(), b.bytes.data(), b.bytes.size());
    return v;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(vtu_output)

BOOST_AUTO_TEST_CASE(a_snapshot_reads_back_bit_for_bit) {
    ParticleSnapshot s;
    s.t_s = 0.125;
    s.channels = {"min", "avg"};
    s.charge.resize(2);
    for (int k = 0; k < 3; ++k) {
        s.position.emplace_back(0.1 * k, -0.2 * k, 1.0 / 3.0 + k);
        s.velocity.emplace_back(1.5 * k, 0.0, -9.81 / (k + 1));
        s.radius.push_back(0.794e-3 * (k + 1));
        s.species.push_back(k % 2);
        s.id.push_back(10 + k);
        s.n_pw_contacts.push_back(3 * k);
        s.n_pp_contacts.push_back(k);
        s.charge[0].push_back(-1.03e-12 * k);
        s.charge[1].push_back(2.5e-11 / (k + 1));
    }
    const fs::path path = fs::temp_directory_path() / ("tribo-vtu-" + std::to_string(::getpid()) + ".vtu");
    write_vtu(path.string(), s);
    const std::string file = slurp(path);
    fs::remove(path);
    BOOST_TEST(file.find("NumberOfPoints=\"3\" NumberOfCells=\"3\"") != std::string::npos);
    const auto b = read_blocks(file);
    BOOST_TEST(values<double>(b.at("radius_m")) == s.radius, boost::test_tools::per_element());
    BOOST_TEST(values<std::int32_t>(b.at("id")) == std::vector<std::int32_t>({10, 11, 12}), boost::test_tools::per_element());
    BOOST_TEST(values<std::int32_t>(b.at("n_pw_contacts")) == std::vector<std::int32_t>({0, 3, 6}), boost::test_tools::per_element());
    BOOST_TEST(values<double>(b.at("charge_avg_C")) == s.charge[1], boost::test_tools::per_element());
    const std::vector<double> x = values<double>(b.at("Points"));
    BOOST_REQUIRE(x.size() == 9u);
    BOOST_TEST(b.at("Points").components == 3);
    for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) BOOST_TEST(x[3 * k + d] == s.position[k][d]);
    const std::vector<double> v = values<double>(b.at("velocity_m_s"));
    BOOST_TEST(v[3 * 2 + 2] == s.velocity[2].z());
    BOOST_TEST(values<std::uint8_t>(b.at("types")) == std::vector<std::uint8_t>(3, 1), boost::test_tools::per_element());  // vertices
    BOOST_TEST(values<std::int64_t>(b.at("offsets")) == std::vector<std::int64_t>({1, 2, 3}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(the_series_lists_each_snapshot_with_its_time) {
    PvdSeries p;
    p.add("vtk/particles_000000100.vtu", 2.5e-4);
    p.add("vtk/particles_000000200.vtu", 5e-4);
    const fs::path path = fs::temp_directory_path() / ("tribo-pvd-" + std::to_string(::getpid()) + ".pvd");
    p.write(path.string());
    const std::string file = slurp(path);
    fs::remove(path);
    const std::regex entry(R"re(<DataSet timestep="([^"]+)" group="" part="0" file="([^"]+)"/>)re");
    std::vector<std::pair<double, std::string>> got;
    for (auto it = std::sregex_iterator(file.begin(), file.end(), entry); it != std::sregex_iterator(); ++it)
        got.emplace_back(std::stod((*it)[1]), (*it)[2]);
    BOOST_REQUIRE(got.size() == 2u);
    BOOST_TEST(got[1].first == 5e-4);
    BOOST_TEST(got[0].second == "vtk/particles_000000100.vtu");
}

BOOST_AUTO_TEST_SUITE_END()
