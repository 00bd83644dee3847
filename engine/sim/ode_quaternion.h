// Bit-exact quaternion storage in ODE bodies.
//
// dBodySetQuaternion re-normalises its input, and normalising is not idempotent in the last
// bit. A snapshot restored through it would differ from the state it was taken from, so the
// World keeps every body's quaternion at a fixed point of ODE's normalisation (canonical):
// then storing it again changes nothing, and continuing from a snapshot is bit-identical.
#pragma once

#include <ode/ode.h>

namespace grove::sim {

// True when ODE's normalisation (dxSafeNormalize4: l = x*x + y*y + z*z + w*w, then each
// component times 1/sqrt(l), in double precision) returns q unchanged. Computed here, without
// a call into ODE; a test checks it against ODE on a million quaternions.
bool ode_normalization_keeps(const double q[4]);

// Makes body b's quaternion canonical: the nearest fixed point (each component within one
// ulp) of ODE's normalisation. Returns false if there is none (the quaternion is then ODE's
// normalised one, and a restore may differ in the last bit).
bool canonicalize_quaternion(dBodyID b);

// Stores q (canonical) in body b so that ODE holds exactly q.
void set_body_quaternion_exact(dBodyID b, const double q[4]);

}  // namespace grove::sim
