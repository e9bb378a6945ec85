// The scene as the host prepared it (host/scene/prepare.h), bound as storage buffers, in the
// kernel's precision (shaders/real.glsl), and what the kernel reads and writes as it samples.
#ifndef RT_SCENE_BUFFERS_GLSL
#define RT_SCENE_BUFFERS_GLSL

layout(std430, binding = RT_BINDING_SPHERES) readonly buffer Spheres { SPHERE_T spheres[]; };
layout(std430, binding = RT_BINDING_MATERIALS) readonly buffer Materials { MATERIAL_T materials[]; };
layout(std430, binding = RT_BINDING_LIGHTS) readonly buffer Lights { LIGHT_T lights[]; };
layout(std430, binding = RT_BINDING_PIXELS) writeonly buffer Pixels { uint pixels[]; };
layout(std430, binding = RT_BINDING_PIXEL_LIST) readonly buffer PixelList { uint pixelList[]; };
layout(std430, binding = RT_BINDING_COUNTERS) buffer Counters { GpuCounters counters; };
layout(std430, binding = RT_BINDING_SUMS) buffer Sums { SAMPLE_SUM_T sums[]; };
layout(push_constant) uniform Push { PushConstants push; };

#endif
