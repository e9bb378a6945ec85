// The precision names (real.glsl) for double; no include guard: a robust kernel switches to them
// and back (primary_hit.glsl). Doubles are core GLSL 4.50; they need the device's shaderFloat64.
#include "real_undef.glsl"
#define REAL double
#define VEC3 dvec3
#define REAL_ROUNDOFF 1.1102230246251565e-16lf  // 2^-53: half the gap between 1 and the next double
#define REAL_MAX 1.7976931348623157e308lf
#define SPHERE_T GpuSphereF64
#define MATERIAL_T GpuMaterialF64
#define LIGHT_T GpuLightF64
#define SAMPLE_SUM_T GpuSampleSumF64
