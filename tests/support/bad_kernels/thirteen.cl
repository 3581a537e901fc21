// A kernel of 13 arguments: tools/check-kernel-args must fail on this folder
// (tests/CMakeLists.txt, kernel_args.thirteen_fails).
__kernel void thirteen(__global const float* a, __global float* b, uint n0, uint n1, uint n2,
                       uint n3, uint n4, uint n5, uint n6, uint n7, uint n8, uint n9, float s) {
    b[get_global_id(0)] = a[get_global_id(0)] * s;
}
