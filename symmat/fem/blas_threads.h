// Thread count of the BLAS behind CHOLMOD's supernodal kernels.
//
// Debian's libcholmod calls whatever BLAS the alternatives system provides, usually the pthread
// build of OpenBLAS, which starts one thread per core and lets idle threads spin in
// sched_yield(). On a small machine they then compete with symmat's own OpenMP loops (the
// gradient gather, the assembly): at 12k tets on 2 cores an optimizer iteration took 1.7x
// longer with two BLAS threads than with one (BUILD_NOTES.md, "BLAS"). The dense blocks of our
// factorizations are small, so one BLAS thread is the better default for the binaries.
#ifndef SYMMAT_FEM_BLAS_THREADS_H_
#define SYMMAT_FEM_BLAS_THREADS_H_

namespace symmat {

// Sets the number of threads of the BLAS library loaded into the process, if that library
// offers a way to (OpenBLAS: openblas_set_num_threads). Returns false, changing nothing, for a
// BLAS without thread control (reference BLAS, ATLAS). num_threads must be at least 1.
bool SetBlasThreads(int num_threads);

// The number of threads of that BLAS (OpenBLAS: openblas_get_num_threads), or 0 for a BLAS
// without thread control.
int BlasThreads();

}  // namespace symmat

#endif  // SYMMAT_FEM_BLAS_THREADS_H_
