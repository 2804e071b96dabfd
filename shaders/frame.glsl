// The surface renderer's per-frame uniform buffer (descriptor set 1, binding 0).
layout(std140, set = 1, binding = 0) uniform Frame { GpuFrame frame; };
