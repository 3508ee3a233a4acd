#include "core/linalg/blas_info.hpp"

#include <dlfcn.h>

#include <climits>
#include <cstdlib>

namespace spinflate::linalg {

namespace {

const std::string& loaded_blas() {
  // dladdr on dgemm_: the library that provides it (Debian's alternatives decide which;
  // LD_LIBRARY_PATH can override). SuiteSparse links the BLAS, so the symbol is there.
  static const std::string name = [] {
    void* gemm = dlsym(RTLD_DEFAULT, "dgemm_");
    Dl_info info{};
    if (!gemm || !dladdr(gemm, &info) || !info.dli_fname) return std::string();
    // The path it was loaded by is often Debian's alternatives link (/lib/…/libblas.so.3):
    // resolved, it names the implementation's directory (…/openblas-pthread/libblas.so.3).
    char resolved[PATH_MAX];
    const std::string file = realpath(info.dli_fname, resolved) ? resolved : info.dli_fname;
    if (file.find("openblas") != std::string::npos) {
      using ConfigFn = char* (*)();
      if (auto* f = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) return std::string(f());
      return std::string("OpenBLAS");
    }
    if (file.find("blis") != std::string::npos) return "BLIS (" + file + ")";
    if (file.find("mkl") != std::string::npos) return "MKL (" + file + ")";
    return std::string();
  }();
  return name;
}

std::mutex& serial_blas_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string optimized_blas() { return loaded_blas(); }

void use_one_blas_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (loaded_blas().find("OpenBLAS") == std::string::npos || std::getenv("OPENBLAS_NUM_THREADS")) return;
    using SetFn = void (*)(int);
    if (auto* f = reinterpret_cast<SetFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
  });
}

BlasCallGuard::BlasCallGuard() {
  static const bool serial = loaded_blas().find("SINGLE_THREADED") != std::string::npos;
  if (serial) lock_.emplace(serial_blas_mutex());
}

}  // namespace spinflate::linalg
