// The scene as the host prepared it (host/scene/prepare.h), bound as storage buffers.
#ifndef RT_SCENE_BUFFERS_GLSL
#define RT_SCENE_BUFFERS_GLSL

layout(std430, binding = RT_BINDING_SPHERES) readonly buffer Spheres { GpuSphere spheres[]; };
layout(std430, binding = RT_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = RT_BINDING_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, binding = RT_BINDING_PIXELS) writeonly buffer Pixels { uint pixels[]; };
layout(push_constant) uniform Push { PushConstants push; };

#endif
