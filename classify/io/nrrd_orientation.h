#pragma once
// The orientation a NRRD header gives (space, space directions) as a volume's metadata, and the
// names of tfwb's spaces in NRRD's "space:" field, for the writer.
#include <array>
#include <string>
#include <string_view>

#include "classify/io/nrrd_header.h"
#include "classify/volume.h"

namespace tfwb {

// "left-posterior-superior" for "LPS" and for "" (unknown, written as LPS as it always was),
// "right-anterior-superior" for "RAS".
std::string_view nrrd_space_of(std::string_view volume_space);

// Sets the volume's metadata().space and .axes from the header: the unit space direction of
// header axis axis_of[i] for volume axis i (-1: an axis the file does not have, then the cross
// product of the other two). LPS and RAS (and their -time forms, whose first three components
// are kept) are named as such; a left-anterior-superior file becomes LPS, its directions' and
// origin's y negated; scanner-xyz, 3D-*-handed and a bare "space dimension: 3" keep their
// directions with an empty space. Without space directions the axes stay the identity.
void read_nrrd_orientation(const NrrdHeader& header, const std::array<int, 3>& axis_of, Volume& volume);

}  // namespace tfwb
