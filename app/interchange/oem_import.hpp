#pragma once
// The state of one object of an OEM at an epoch, in the simulation's inertial frame: the segment
// of that OBJECT_NAME (or, when several have it, the one that covers the epoch) is interpolated
// as it says (oem_interpolation.hpp) and turned into GCRF axes: EME2000 by the inverse frame
// bias, an ITRF by the model's Earth rotation at the epoch (sim/ephemeris/reference_frame.hpp), GCRF and
// ICRF (centred at the Earth) as they are.
#include <filesystem>
#include <string>

#include "app/interchange/oem_reader.hpp"
#include "sim/ephemeris/reference_frame.hpp"

namespace ff::oem {

// km and km/s. Throws OemError at the file's position: no segment of that name (naming those
// present), a CENTER_NAME other than EARTH, an epoch outside the object's samples.
StateVector inertial_state_at(const Message& message, const std::filesystem::path& path, const std::string& object_name,
                              const Epoch& epoch);

}  // namespace ff::oem
