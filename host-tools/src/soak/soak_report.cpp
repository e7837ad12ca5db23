#include <cstdarg>
#include <cstdio>
#include <string>

#include "suitkf/soak/soak_run.hpp"

namespace suitkf::soak {
namespace {

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

using ull = unsigned long long;

}  // namespace

std::string format_soak_text(const SoakReport& r) {
  std::string s;
  s +=
      fmt("soak: %.0f s simulated at %.0f Hz in %.1f s wall (%.0fx real time), seed %llu, "
          "joint constraints %s\n",
          r.simulated_s, r.rate_hz, r.wall_s, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0,
          static_cast<ull>(r.seed), r.constraints ? "on" : "off");
  s +=
      fmt("frames: %llu sent, %llu logged, %llu lost (%llu lost on the link by the fault "
          "injector), %llu bad frames logged raw; %s\n",
          static_cast<ull>(r.frames_sent), static_cast<ull>(r.frames_logged),
          static_cast<ull>(r.frames_lost), static_cast<ull>(r.frames_lost_on_link),
          static_cast<ull>(r.bad_frames),
          r.accounted() ? "every frame accounted for" : "NOT ACCOUNTED FOR");
  if (r.log_verified) {
    s +=
        fmt("log: %.1f MB, read back %llu frames, %llu gaps (%llu missed), %llu corrupt "
            "records, %llu undecodable frames\n",
            r.log_bytes / 1e6, static_cast<ull>(r.log_poses), static_cast<ull>(r.log_gaps),
            static_cast<ull>(r.log_missed), static_cast<ull>(r.log_corrupt),
            static_cast<ull>(r.log_undecodable));
  }
  s +=
      fmt("device: rate %.2f..%.2f Hz (diagnostics), %llu overruns, %llu stale segment-frames, "
          "%llu samples lost on the bus (garbage bytes %u, bad header %u, bad length %u, "
          "bad checksum %u, non-finite %u), UART overflow %llu bytes, dropped sensors "
          "reported fresh %llu\n",
          r.measured_rate_hz_min, r.measured_rate_hz_max, static_cast<ull>(r.overruns),
          static_cast<ull>(r.stale_segment_frames), static_cast<ull>(r.bus_lost_samples),
          r.garbage_bytes, r.bad_header, r.bad_length, r.bad_checksum, r.non_finite,
          static_cast<ull>(r.uart_overflow_bytes), static_cast<ull>(r.dropout_frames_not_flagged));
  s +=
      fmt("faults: %u episodes, %u recovered (within 1 deg of the clean run); largest "
          "excursion %.2f deg (%s, at %.1f s); recovery mean %.3f s, max %.3f s; largest "
          "error 1 s after a fault %.3f deg\n",
          r.episodes, r.recovered, r.max_excursion_deg, r.max_excursion_kind.c_str(),
          r.max_excursion_at_s, r.mean_recovery_s, r.max_recovery_s, r.error_after_1s_max_deg);
  s += "  kind                 episodes recovered  max excursion deg  max recovery s\n";
  for (int k = 0; k < kFaultKinds; ++k) {
    const KindFigures& f = r.kinds[k];
    s += fmt("  %-20s %8u %9u %18.2f %15.3f\n", fault_name(static_cast<FaultKind>(k)), f.episodes,
             f.recovered, f.max_excursion_deg, f.max_recovery_s);
  }
  s += fmt("memory: VmRSS %ld kB at start, %ld kB at end; VmHWM %ld kB at start, %ld kB at end\n",
           r.memory_start.rss_kb, r.memory_end.rss_kb, r.memory_start.hwm_kb, r.memory_end.hwm_kb);
  if (!r.error.empty()) s += "error: " + r.error + "\n";
  return s;
}

std::string format_soak_json(const SoakReport& r) {
  std::string s = "{";
  s +=
      fmt("\"simulated_s\": %.3f, \"wall_s\": %.3f, \"rate_hz\": %.1f, \"seed\": %llu, "
          "\"constraints\": %s, ",
          r.simulated_s, r.wall_s, r.rate_hz, static_cast<ull>(r.seed),
          r.constraints ? "true" : "false");
  s +=
      fmt("\"frames_sent\": %llu, \"frames_logged\": %llu, \"frames_lost\": %llu, "
          "\"frames_lost_on_link\": %llu, \"bad_frames\": %llu, \"accounted\": %s, ",
          static_cast<ull>(r.frames_sent), static_cast<ull>(r.frames_logged),
          static_cast<ull>(r.frames_lost), static_cast<ull>(r.frames_lost_on_link),
          static_cast<ull>(r.bad_frames), r.accounted() ? "true" : "false");
  s += fmt(
      "\"log\": {\"verified\": %s, \"bytes\": %llu, \"frames\": %llu, \"gaps\": %llu, "
      "\"missed\": %llu, \"corrupt_records\": %llu, \"undecodable\": %llu}, ",
      r.log_verified ? "true" : "false", static_cast<ull>(r.log_bytes),
      static_cast<ull>(r.log_poses), static_cast<ull>(r.log_gaps), static_cast<ull>(r.log_missed),
      static_cast<ull>(r.log_corrupt), static_cast<ull>(r.log_undecodable));
  s +=
      fmt("\"device\": {\"rate_hz_min\": %.2f, \"rate_hz_max\": %.2f, \"overruns\": %llu, "
          "\"stale_segment_frames\": %llu, \"bus_lost_samples\": %llu, \"garbage_bytes\": %u, "
          "\"bad_header\": %u, \"bad_length\": %u, \"bad_checksum\": %u, \"non_finite\": %u, "
          "\"uart_overflow_bytes\": %llu, \"dropout_frames_not_flagged\": %llu}, ",
          r.measured_rate_hz_min, r.measured_rate_hz_max, static_cast<ull>(r.overruns),
          static_cast<ull>(r.stale_segment_frames), static_cast<ull>(r.bus_lost_samples),
          r.garbage_bytes, r.bad_header, r.bad_length, r.bad_checksum, r.non_finite,
          static_cast<ull>(r.uart_overflow_bytes), static_cast<ull>(r.dropout_frames_not_flagged));
  s +=
      fmt("\"episodes\": %u, \"recovered\": %u, \"max_excursion_deg\": %.4f, "
          "\"max_excursion_kind\": \"%s\", \"max_excursion_at_s\": %.3f, "
          "\"mean_recovery_s\": %.4f, \"max_recovery_s\": %.4f, "
          "\"error_after_1s_max_deg\": %.4f, \"kinds\": {",
          r.episodes, r.recovered, r.max_excursion_deg, r.max_excursion_kind.c_str(),
          r.max_excursion_at_s, r.mean_recovery_s, r.max_recovery_s, r.error_after_1s_max_deg);
  for (int k = 0; k < kFaultKinds; ++k) {
    const KindFigures& f = r.kinds[k];
    s +=
        fmt("%s\"%s\": {\"episodes\": %u, \"recovered\": %u, \"max_excursion_deg\": %.4f, "
            "\"max_recovery_s\": %.4f}",
            k > 0 ? ", " : "", fault_name(static_cast<FaultKind>(k)), f.episodes, f.recovered,
            f.max_excursion_deg, f.max_recovery_s);
  }
  s +=
      fmt("}, \"memory_kb\": {\"rss_start\": %ld, \"rss_end\": %ld, \"hwm_start\": %ld, "
          "\"hwm_end\": %ld}",
          r.memory_start.rss_kb, r.memory_end.rss_kb, r.memory_start.hwm_kb, r.memory_end.hwm_kb);
  if (!r.error.empty()) s += ", \"error\": \"" + r.error + "\"";
  s += "}\n";
  return s;
}

}  // namespace suitkf::soak
