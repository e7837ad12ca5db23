// Status codes of the estimator: errors are values, nothing throws or asserts on input.
#pragma once

#include <cstdint>

namespace suitkf {

enum class Status : uint8_t {
  kOk = 0,
  // Body-model validation.
  kTooManySegments,
  kNoSegments,
  kRootNotFirst,      // segment 0 must be the root (no parent)
  kMultipleRoots,     // only segment 0 may have no parent
  kUnknownParent,     // parent index out of range
  kParentAfterChild,  // parents must come before their children (topological order)
  kNonUnitAxis,       // a joint axis or a mounting quaternion is not of unit length
  kNonFiniteValue,    // NaN or infinity in an offset, axis, range or rotation
  kBadRange,          // a joint-angle range with lower bound above upper bound
  // Per-sample statuses.
  kSampleNonFinite,  // rejected: NaN or infinity in the sample
  kSampleNotUnit,    // rejected: quaternion norm too far from 1
  kBadArgument,
  kSampleOutlier,  // rejected: failed the outlier gate (FilterSettings::outlier_gate)
};

constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kTooManySegments:
      return "more segments than the compile-time capacity";
    case Status::kNoSegments:
      return "no segments";
    case Status::kRootNotFirst:
      return "segment 0 is not the root";
    case Status::kMultipleRoots:
      return "more than one root segment";
    case Status::kUnknownParent:
      return "parent index out of range";
    case Status::kParentAfterChild:
      return "a parent comes after its child";
    case Status::kNonUnitAxis:
      return "an axis or rotation is not of unit length";
    case Status::kNonFiniteValue:
      return "a value is NaN or infinite";
    case Status::kBadRange:
      return "a joint-angle range has its lower bound above its upper bound";
    case Status::kSampleNonFinite:
      return "sample rejected: not finite";
    case Status::kSampleNotUnit:
      return "sample rejected: quaternion not of unit length";
    case Status::kBadArgument:
      return "bad argument";
    case Status::kSampleOutlier:
      return "sample rejected: an outlier against the prediction";
  }
  return "unknown status";
}

}  // namespace suitkf
