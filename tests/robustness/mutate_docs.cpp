// Writes COUNT mutated documents (mutation.h over seeds.h) into DIR as mutant-NNNN.svg, for
// cli_mutation.py to run the CLI on: one mutation engine for the in-process and the process
// tests. Usage: mutate_docs DIR COUNT SEED

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "mutation.h"
#include "seeds.h"

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: mutate_docs DIR COUNT SEED\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    const long count = std::strtol(argv[2], nullptr, 10);
    std::mt19937 rng(static_cast<std::mt19937::result_type>(std::strtoul(argv[3], nullptr, 10)));
    std::filesystem::create_directories(dir);
    const std::vector<std::string> seeds = vellum::testing::seed_documents();
    for (long i = 0; i < count; ++i) {
        std::string doc = seeds[static_cast<std::size_t>(i) % seeds.size()];
        const auto edits = 1 + static_cast<unsigned>(rng() % 3);
        for (unsigned k = 0; k < edits; ++k) doc = vellum::testing::mutate(std::move(doc), rng);
        char name[32];
        std::snprintf(name, sizeof name, "mutant-%04ld.svg", i);
        std::ofstream(dir / name, std::ios::binary) << doc;
    }
    return 0;
}
