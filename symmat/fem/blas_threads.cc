#include "symmat/fem/blas_threads.h"

#include <dlfcn.h>
#include <glog/logging.h>

namespace symmat {

bool SetBlasThreads(int num_threads) {
  CHECK_GE(num_threads, 1);
  // Looked up at run time so that symmat links against the generic libblas.so.3 and works with
  // any BLAS the alternatives system selects.
  using SetThreads = void (*)(int);
  auto set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set_threads == nullptr) return false;
  set_threads(num_threads);
  return true;
}

int BlasThreads() {
  // Looked up once: the factorization and the solves ask at every call.
  using GetThreads = int (*)();
  static const auto get_threads =
      reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return get_threads == nullptr ? 0 : get_threads();
}

}  // namespace symmat
