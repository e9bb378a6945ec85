// The precision a kernel computes in: float, or double when built with RT_FLOAT64. The
// reference methods are written once against the names real_float.glsl and real_double.glsl
// define (a robust kernel switches to double and back for its primary rays: primary_hit.glsl).
#ifndef RT_REAL_GLSL
#define RT_REAL_GLSL

#ifdef RT_FLOAT64
#include "real_double.glsl"
#else
#include "real_float.glsl"
#endif

#endif
