// The reverse-communication entry point of L-BFGS-B 3.0 (Debian liblbfgsb), as gfortran exports
// it: every argument by reference, the lengths of the two CHARACTER*60 arguments appended.
#ifndef SYMMAT_INTERNAL_LBFGSB_FORTRAN_H_
#define SYMMAT_INTERNAL_LBFGSB_FORTRAN_H_

#include <cstddef>

extern "C" void setulb_(const int* n, const int* m, double* x, const double* l, const double* u,
                        const int* nbd, double* f, double* g, const double* factr,
                        const double* pgtol, double* wa, int* iwa, char* task, const int* iprint,
                        char* csave, int* lsave, int* isave, double* dsave, size_t task_length,
                        size_t csave_length);

#endif  // SYMMAT_INTERNAL_LBFGSB_FORTRAN_H_
