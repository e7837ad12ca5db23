/* A QEMU TCG plugin that counts the guest instructions a run executes and prints the total when
 * QEMU exits: "insns N", to the file named by the argument out=PATH, else to stderr.
 *
 *   qemu-system-arm ... -plugin libsuitkf_insn_count.so,out=count.txt
 *
 * Every translation block gets an inline add of its instruction count to one counter, executed
 * each time the block runs (the whole block counts, also when an exception leaves it early: the
 * benchmark images only leave a block early at their semihosting calls, which are the same in
 * the runs it subtracts). One counter: the boards are single-core.
 *
 * Debian's QEMU 7.2 ships no qemu-plugin.h, so the part of the plugin API (version 1, QEMU 7.2)
 * used here is declared below; QEMU resolves these symbols in itself when it loads the plugin. */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define QEMU_PLUGIN_EXPORT __attribute__((visibility("default")))

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* not looked into */
struct qemu_plugin_tb;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op,
                                              void* ptr, uint64_t imm);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);

QEMU_PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t g_insns;
static char g_out[4096];

static void on_tb_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &g_insns,
                                           qemu_plugin_tb_n_insns(tb));
}

static void on_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  FILE* f = g_out[0] != '\0' ? fopen(g_out, "w") : NULL;
  fprintf(f != NULL ? f : stderr, "insns %" PRIu64 "\n", g_insns);
  if (f != NULL) fclose(f);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                           char** argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "out=", 4) == 0) {
      if (strlen(argv[i] + 4) >= sizeof g_out) return -1;
      strcpy(g_out, argv[i] + 4);
    } else {
      fprintf(stderr, "insn_count: unknown argument '%s' (only out=PATH)\n", argv[i]);
      return -1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_translate);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
