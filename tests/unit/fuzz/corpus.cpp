#include "corpus.h"

#include "mutators.h"

namespace tribo::fuzz {

const std::vector<Family>& families() {
    static const std::vector<Family> f = {
        {"case_files", Command::dem, {InputFile::case_file}, 20240601},
        {"materials_file", Command::dem, {InputFile::materials}, 20240602},
        {"charging_tables", Command::dem, {InputFile::species_params, InputFile::pair_params}, 20240603},
        {"dem_statistics", Command::reduced, {InputFile::contact_stats, InputFile::particles, InputFile::dA_distribution}, 20240604},
    };
    return f;
}

std::vector<Mutant> corpus(const Family& family, const Scenario& scenario) {
    Rng rng(family.seed);
    std::vector<Mutant> all;
    for (InputFile f : family.files) {
        const std::string& base = scenario.base(f);
        std::vector<Mutant> m = file_mutants(f, base, rng);
        const bool toml = f == InputFile::case_file || f == InputFile::materials;
        // Draws per mutation kind: more for the files with many keys or columns, fewer for the
        // statistics files beside contact_stats.csv (whose reading is what tribo reduced adds).
        const std::size_t per_kind = f == InputFile::particles || f == InputFile::dA_distribution ? 1 : toml ? 4 : 2;
        std::vector<Mutant> k = toml ? toml_mutants(f, base, rng, per_kind) : csv_mutants(f, base, rng, per_kind);
        all.insert(all.end(), m.begin(), m.end());
        all.insert(all.end(), k.begin(), k.end());
        const std::vector<Mutant> s = size_mutants(f, base);
        all.insert(all.end(), s.begin(), s.end());
    }
    return all;
}

}  // namespace tribo::fuzz
