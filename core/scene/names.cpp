// Breach: scene-file names of the enumerations in scene.h (the strings of cases/README.md).
#include "core/scene/scene.h"

namespace breach {

const char* to_string(KernelKind k) {
  switch (k) {
    case KernelKind::wendland: return "wendland";
    case KernelKind::cubic: return "cubic";
  }
  return "?";
}

const char* to_string(ViscosityKind k) {
  switch (k) {
    case ViscosityKind::artificial: return "artificial";
    case ViscosityKind::laminar: return "laminar";
    case ViscosityKind::laminar_sps: return "laminar+sps";
    case ViscosityKind::non_newtonian: return "non-newtonian";
  }
  return "?";
}

const char* to_string(DensityDiffusionKind k) {
  switch (k) {
    case DensityDiffusionKind::none: return "none";
    case DensityDiffusionKind::molteni: return "molteni";
    case DensityDiffusionKind::fourtakas: return "fourtakas";
    case DensityDiffusionKind::fourtakas_full: return "fourtakas-full";
  }
  return "?";
}

const char* to_string(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::verlet: return "verlet";
    case IntegratorKind::symplectic: return "symplectic";
  }
  return "?";
}

const char* to_string(ShearRateKind k) {
  switch (k) {
    case ShearRateKind::sph: return "sph";
    case ShearRateKind::fda: return "fda";
  }
  return "?";
}

const char* to_string(ViscousForm k) {
  switch (k) {
    case ViscousForm::morris: return "morris";
    case ViscousForm::constitutive: return "constitutive";
  }
  return "?";
}

const char* to_string(ShiftingKind k) {
  switch (k) {
    case ShiftingKind::none: return "none";
    case ShiftingKind::nobound: return "nobound";
    case ShiftingKind::nofixed: return "nofixed";
    case ShiftingKind::full: return "full";
  }
  return "?";
}

const char* to_string(ProbeKind k) {
  switch (k) {
    case ProbeKind::front: return "front";
    case ProbeKind::height: return "height";
    case ProbeKind::pressure: return "pressure";
    case ProbeKind::force: return "force";
    case ProbeKind::tip: return "tip";
    case ProbeKind::volume: return "volume";
  }
  return "?";
}

}  // namespace breach
