// The whole fixed_point library (aibo::fx): Q formats and their arithmetic (q.h), elementary
// functions (elementary.h), angles (trig.h), 3x3 symmetric matrices and Mahalanobis distance
// (sym3.h), deterministic random numbers (random.h). API, formats and error bounds:
// docs/fixed_point.md.
#ifndef AIBO_FIXED_POINT_FIXED_POINT_H
#define AIBO_FIXED_POINT_FIXED_POINT_H

#include "fixed_point/elementary.h"
#include "fixed_point/q.h"
#include "fixed_point/random.h"
#include "fixed_point/sym3.h"
#include "fixed_point/trig.h"

#endif
