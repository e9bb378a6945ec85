// The precision a kernel computes in: float, or double when built with RT_FLOAT64. The
// reference methods are written once against these names.
#ifndef RT_REAL_GLSL
#define RT_REAL_GLSL

#ifdef RT_FLOAT64
#extension GL_ARB_gpu_shader_fp64 : enable
#define REAL double
#define VEC3 dvec3
#define REAL_ROUNDOFF 1.1102230246251565e-16lf  // 2^-53: half the gap between 1 and the next double
#define REAL_MAX 1.7976931348623157e308lf
#define SPHERE_T GpuSphereF64
#define MATERIAL_T GpuMaterialF64
#define LIGHT_T GpuLightF64
#define SAMPLE_SUM_T GpuSampleSumF64
#else
#define REAL float
#define VEC3 vec3
#define REAL_ROUNDOFF 5.9604644775390625e-8  // 2^-24: half the gap between 1 and the next float
#define REAL_MAX RT_FLOAT_MAX
#define SPHERE_T GpuSphere
#define MATERIAL_T GpuMaterial
#define LIGHT_T GpuLight
#define SAMPLE_SUM_T GpuSampleSum
#endif

#endif
