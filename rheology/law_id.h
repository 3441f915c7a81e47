// Breach: the identifiers of the viscosity laws (scene names in registry.cpp). A header of
// its own so that device code (rheology/any_law.h) can name a law without the registry.
#pragma once

namespace breach::rheology {

enum class LawId { newtonian, power_law, bingham, herschel_bulkley, herschel_bulkley_papanastasiou, bi_viscosity };

}  // namespace breach::rheology
