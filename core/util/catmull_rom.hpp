#pragma once
// The Catmull-Rom cubic between b (w = 0) and c (w = 1), with a before b and d after c: it passes
// through every sample and its slope is continuous across them. Motion resampled by it keeps its
// short swings and a continuous speed; linear interpolation low-passes the motion (a 0.3-s swing
// loses 5%) and puts a kink in its speed at every sample.
namespace groovenet {

inline double catmull_rom(double a, double b, double c, double d, double w) {
  return b + 0.5 * w * (c - a) + w * w * (a - 2.5 * b + 2 * c - 0.5 * d) + w * w * w * (1.5 * (b - c) + 0.5 * (d - a));
}

}  // namespace groovenet
