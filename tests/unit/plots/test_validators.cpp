// plots/validate.h: the checks reject what they must (truncated or corrupted files, text), so
// that passing them means something.
#include <boost/test/unit_test.hpp>

#include "plots/figure.h"
#include "plots/validate.h"
#include "tests/unit/plots/temp_dir.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

using namespace tribo::plots;
using tribo::plots::testing::TempDir;
namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path write_bytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(validators)

BOOST_AUTO_TEST_CASE(png_and_svg_checks_reject_damaged_files) {
    TempDir dir;
    const WrittenFigure w = write_figure(testing::small_figure("real"), dir.path());
    const std::string png = bytes_of(w.png), svg = bytes_of(w.svg);
    BOOST_TEST(is_png(w.png));
    BOOST_TEST(is_svg(w.svg));

    const fs::path d = dir.path();
    BOOST_TEST(!is_png(write_bytes(d / "cut-end.png", png.substr(0, png.size() - 1))));  // IEND's CRC cut
    BOOST_TEST(!is_png(write_bytes(d / "cut-half.png", png.substr(0, png.size() / 2))));
    BOOST_TEST(!is_png(write_bytes(d / "signature.png", png.substr(0, 8))));
    BOOST_TEST(!is_png(write_bytes(d / "trailing.png", png + "x")));  // IEND not at the end
    std::string flipped = png;
    flipped[png.size() / 2] ^= 0x01;  // one bit inside the image data: a CRC no longer matches
    BOOST_TEST(!is_png(write_bytes(d / "flipped.png", flipped)));
    BOOST_TEST(!is_png(write_bytes(d / "text.png", "this is a text file, not a PNG\n")));
    BOOST_TEST(!is_png(write_bytes(d / "empty.png", "")));
    BOOST_TEST(!is_png(d / "missing.png"));
    BOOST_TEST(!is_png(w.svg));

    BOOST_TEST(!is_svg(write_bytes(d / "cut.svg", svg.substr(0, svg.size() / 2))));
    BOOST_TEST(!is_svg(write_bytes(d / "cut-close.svg", svg.substr(0, svg.rfind("</svg>") + 5))));
    BOOST_TEST(!is_svg(write_bytes(d / "text.svg", "this is a text file </svg>\n")));
    BOOST_TEST(!is_svg(write_bytes(d / "no-element.svg", "<?xml version=\"1.0\"?>\n<svgfoo/></svg>\n")));
    BOOST_TEST(!is_svg(d / "missing.svg"));
    BOOST_TEST(!is_svg(w.png));
    BOOST_TEST(is_svg(write_bytes(d / "minimal.svg", "  <svg xmlns=\"http://www.w3.org/2000/svg\"></svg>\n\n")));
}

BOOST_AUTO_TEST_CASE(data_readers_name_the_file_and_line_of_a_bad_row) {
    TempDir dir;
    const fs::path csv = write_bytes(dir.path() / "bad.csv", "# c\nseries,x,y,y_low,y_high\n\"a,b\",1,2,NaN,NaN\n\"a\",1,x,3,4\n");
    try {
        read_csv_data(csv);
        BOOST_ERROR("a non-number in the CSV: must throw");
    } catch (const std::runtime_error& e) {
        BOOST_TEST(std::string(e.what()).find(csv.string() + ":4: 'x' is not a number") != std::string::npos);
    }
    const fs::path gp = write_bytes(dir.path() / "bad.gp", "$s0 << EOD\n1 2 3\nEOD\n");
    try {
        read_script_data(gp);
        BOOST_ERROR("three columns in a datablock: must throw");
    } catch (const std::runtime_error& e) {
        BOOST_TEST(std::string(e.what()).find(gp.string() + ":2:") != std::string::npos);
    }
    const fs::path open_block = write_bytes(dir.path() / "open.gp", "$s0 << EOD\n1 2 3 4\n");
    BOOST_CHECK_THROW(read_script_data(open_block), std::runtime_error);
    BOOST_CHECK_THROW(read_csv_data(dir.path() / "missing.csv"), std::runtime_error);
}

BOOST_AUTO_TEST_SUITE_END()
