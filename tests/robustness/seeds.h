#pragma once

// The documents the robustness tests mutate: the fixtures, the example, recorded fuzz
// regressions, and small inline documents for what those lack, so mutations reach every
// element reader.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace vellum::testing {

// Small documents for what the fixtures lack, so mutations reach every element reader.
inline const char* const kInlineSeeds[] = {
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
     width="64" height="64" viewBox="0 0 64 64">
  <defs>
    <linearGradient id="lg" x1="0" y1="0" x2="1" y2="1" spreadMethod="reflect">
      <stop offset="0" stop-color="red"/><stop offset="50%" stop-color="#0f0" stop-opacity=".5"/>
    </linearGradient>
    <radialGradient id="rg" href="#lg" cx="32" cy="32" r="20" fx="40" fy="30" fr="2"
                    gradientUnits="userSpaceOnUse" gradientTransform="rotate(30 32 32)"/>
    <pattern id="pt" width="8" height="8" patternUnits="userSpaceOnUse" viewBox="0 0 4 4">
      <circle cx="2" cy="2" r="1.5" fill="url(#rg) blue"/>
    </pattern>
    <clipPath id="cp" clipPathUnits="objectBoundingBox"><rect width=".8" height=".8"/></clipPath>
    <mask id="mk" maskUnits="userSpaceOnUse" x="0" y="0" width="64" height="64">
      <rect width="64" height="64" fill="white" opacity=".6"/>
    </mask>
  </defs>
  <g clip-path="url(#cp)" mask="url(#mk)" opacity=".9">
    <rect x="4" y="4" width="56" height="56" fill="url(#lg)" stroke="url(#pt)" stroke-width="4"/>
    <use xlink:href="#c1" x="5" transform="scale(1.1)"/>
  </g>
  <circle id="c1" cx="20" cy="20" r="10" fill="url(#pt)" stroke-dasharray="3 1 2"
          stroke="black"/>
</svg>)svg",
    R"svg(<?xml version="1.0"?>
<!DOCTYPE svg [<!ENTITY a "<rect width='10' height='10'/>"><!ENTITY b "&a;&a;&a;">]>
<svg xmlns="http://www.w3.org/2000/svg" width="48" height="32">
  <style>.k { fill: teal } #t > tspan { font-size: 8px }</style>
  <switch><g systemLanguage="en">&b;</g><rect width="4" height="4"/></switch>
  <text id="t" x="2 6 10" y="20" dy="1" rotate="5 10" font-family="serif" letter-spacing="1"
        class="k" text-anchor="middle" xml:space="preserve">AV <tspan dx="2">fi</tspan></text>
  <svg x="10" y="10" width="20" height="10" viewBox="0 0 10 5" overflow="hidden"
       preserveAspectRatio="xMidYMid slice">
    <path d="M0 0 C 3 8 7 -3 10 5 A 4 2 30 1 0 2 2 Q 5 5 9 1 T 1 1 Z" fill-rule="evenodd"/>
  </svg>
  <symbol id="s" viewBox="0 0 2 2"><ellipse cx="1" cy="1" rx="1" ry=".5"/></symbol>
  <use href="#s" width="8" height="8"/>
  <image x="30" y="0" width="16" height="16" href="data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg=="/>
  <polyline points="1,1 5,9 9 1" stroke="red" stroke-linejoin="round" fill="none"/>
</svg>)svg",
};

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Every seed, in a stable order.
inline std::vector<std::string> seed_documents() {
    std::vector<std::string> seeds(std::begin(kInlineSeeds), std::end(kInlineSeeds));
    for (const char* dir : {VELLUM_FIXTURES_DIR "/svg", VELLUM_FIXTURES_DIR "/fuzz"}) {
        if (!std::filesystem::is_directory(dir)) continue;
        std::vector<std::filesystem::path> files;
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            files.push_back(entry.path());
        std::sort(files.begin(), files.end());  // Directory order is not stable.
        for (const std::filesystem::path& f : files) seeds.push_back(read_file(f));
    }
    seeds.push_back(read_file(VELLUM_SOURCE_DIR "/examples/shapes.svg"));
    return seeds;
}

}  // namespace vellum::testing
