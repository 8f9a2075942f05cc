#pragma once
// PETSc 3.18 (Debian 12) predates PETSC_SUCCESS (3.19).
#include <petscsys.h>
#ifndef PETSC_SUCCESS
#define PETSC_SUCCESS 0
#endif
