#pragma once
// The fCal phantom 2.0 (three N patterns, nine wires) as PLUS's device set
// PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml defines it, typed in for tests that must
// not depend on the config reader.
#include "core/data/phantom_definition.h"

namespace uscal::testing {

inline PhantomDefinition FcalPhantom20() {
  PhantomDefinition phantom;
  phantom.name = "fCAL 2.0";
  phantom.wires = {{"7:G1_g1", {30, 0, 20}, {30, 40, 20}}, {"8:L1_h1", {55, 0, 20}, {35, 40, 20}},
                   {"9:M1_m1", {60, 0, 20}, {60, 40, 20}}, {"4:G3_g3", {30, 0, 10}, {30, 40, 10}},
                   {"5:H3_l3", {35, 0, 10}, {55, 40, 10}}, {"6:M3_m3", {60, 0, 10}, {60, 40, 10}},
                   {"1:H5_h5", {35, 0, 0}, {35, 40, 0}},   {"2:L5_i5", {55, 0, 0}, {40, 40, 0}},
                   {"3:M5_m5", {60, 0, 0}, {60, 40, 0}}};
  phantom.patterns = {{{0, 1, 2}}, {{3, 4, 5}}, {{6, 7, 8}}};
  return phantom;
}

}  // namespace uscal::testing
