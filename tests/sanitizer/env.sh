# Sourced by `make test` before the clang sanitizer build's ctest: every test,
# and every terrace process a test starts, runs under these options.
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:check_initialization_order=1"
# use_tls=0: clang 14's LeakSanitizer misreads glibc 2.36's dynamic TLS blocks of
# dlopen()ed libraries (libOSMesa and its LLVM) — "DTLS 13 at 0x413d-0x180000523f",
# then "Tracer caught signal 11" at exit, depending only on the memory layout (a
# longer -o path in a campaign child was enough). Without TLS as roots, an object
# reachable only from a thread_local would be reported as leaked: terrace keeps none.
export LSAN_OPTIONS="suppressions=$src/tests/sanitizer/lsan.supp:print_suppressions=0:use_tls=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
