// The suit every board of this repository runs, one definition for the firmware images, the
// simulator and the tests: the 23-segment, 17-sensor layout of topologies/suit23.hpp with its
// joint constraints, the bus id (Xbus BID) of each sensor, and the segments' orientations in the
// two calibration poses.
#pragma once

#include <cstdint>

#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/firmware/suit_config.hpp"

namespace suitkf::boards {

inline constexpr int kSuitSegments = topologies::kSuit23Count;
inline constexpr float kSuitRateHz = 100.0f;  // the sensors' rate (and data/suit's)
// The sensors' orientation noise, degrees RMS per axis: the dynamic accuracy of the Xsens MTi and
// MTx (Xbus) sensors, "2 deg RMS" (Xsens, "MTi and MTx User Manual and Technical Documentation",
// MT0100P, sec. 4.2; static: 0.5 deg roll/pitch, 1 deg heading).
inline constexpr float kSuitSensorNoiseDeg = 2.0f;

// BID of each segment's sensor: 1..17 in segment order; 0 where suit23.hpp has no sensor.
// clang-format off
inline constexpr uint8_t kSuitSensorIds[kSuitSegments] = {
    1,            // Pelvis
    0, 0, 0,      // L5, L3, T12
    2, 0, 3,      // T8, Neck, Head
    4, 5, 6, 7,   // RightShoulder, RightUpperArm, RightForeArm, RightHand
    8, 9, 10, 11, // LeftShoulder, LeftUpperArm, LeftForeArm, LeftHand
    12, 13, 14, 0,  // RightUpperLeg, RightLowerLeg, RightFoot, RightToe
    15, 16, 17, 0,  // LeftUpperLeg, LeftLowerLeg, LeftFoot, LeftToe
};
// clang-format on

// T-pose: the rest pose of suit23.hpp, every segment aligned with the world (Y up, Z forward,
// X to the wearer's left). N-pose: the same with the arms hanging down, palms facing the thighs:
// the right arm chain turned +90 deg about Z (its -X bone onto -Y), the left one -90 deg.
inline constexpr float kHalfSqrt2 = 0.70710678f;
// clang-format off
inline constexpr float kSuitTPose[kSuitSegments][4] = {
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
};
inline constexpr float kSuitNPose[kSuitSegments][4] = {
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
    {1, 0, 0, 0},
    {1, 0, 0, 0},                                    // RightShoulder (the clavicle stays)
    {kHalfSqrt2, 0, 0, kHalfSqrt2},                  // RightUpperArm
    {kHalfSqrt2, 0, 0, kHalfSqrt2},                  // RightForeArm
    {kHalfSqrt2, 0, 0, kHalfSqrt2},                  // RightHand
    {1, 0, 0, 0},                                    // LeftShoulder
    {kHalfSqrt2, 0, 0, -kHalfSqrt2},                 // LeftUpperArm
    {kHalfSqrt2, 0, 0, -kHalfSqrt2},                 // LeftForeArm
    {kHalfSqrt2, 0, 0, -kHalfSqrt2},                 // LeftHand
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
    {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0},
};
// clang-format on

inline constexpr firmware::SuitConfig kSuit = {
    topologies::kSuit23,
    topologies::kSuit23Joints,
    kSuitSegments,
    kSuitSensorIds,
    kSuitNPose,
    kSuitTPose,
    firmware::topology_hash(topologies::kSuit23, kSuitSegments),
};

}  // namespace suitkf::boards
