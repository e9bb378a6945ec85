// Clears the precision names (real.glsl) before real_float.glsl or real_double.glsl sets them.
#undef REAL
#undef VEC3
#undef REAL_ROUNDOFF
#undef REAL_MAX
#undef SPHERE_T
#undef MATERIAL_T
#undef LIGHT_T
#undef SAMPLE_SUM_T
