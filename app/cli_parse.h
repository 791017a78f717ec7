#pragma once
// Parsing shared by the commands: option values that are not plain numbers. Each throws
// tfwb::Error naming the option and what it expected.
#include <string>
#include <utility>
#include <vector>

#include "classify/io/volume_crop.h"
#include "render/image/image.h"

namespace tfwb::app {

// "WIDTHxHEIGHT", both in 1..16384.
std::pair<int, int> parse_size(const std::string& text, const std::string& option = "--size");
// "a,b,c": non-empty items, without surrounding spaces.
std::vector<std::string> split_list(const std::string& text, const std::string& option);
// "--background r,g,b": three numbers in [0, 1].
Rgbf parse_background(const std::string& text);
// "0.25,1,4": positive finite numbers.
std::vector<double> parse_positive_numbers(const std::string& text, const std::string& option);
// "X0:X1,Y0:Y1,Z0:Z1": whole non-negative voxel indices, each range half-open (not checked
// against a volume here).
VoxelBox parse_crop(const std::string& text, const std::string& option);
// --samples-per-slab: auto (kAutomaticSamplesPerSlab) or a count of 1 to kMaxSamplesPerSlab.
int parse_samples_per_slab(const std::string& text);

}  // namespace tfwb::app
