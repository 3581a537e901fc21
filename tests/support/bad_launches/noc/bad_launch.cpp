// Not built: tools/check-launches must fail on this tree (tests/CMakeLists.txt,
// launches.bare_size_fails). The first launch picks its own work-group, the second says why
// it is one work-item, the third takes its work-group from the launch table.
void launches(noc::Kernel& k, noc::Kernel& scan, const noc::LaunchParams& lp, cl_uint n) {
    k.launch(cl::NDRange(round_up(n, 64)), cl::NDRange(64), n);
    // One work-item by design: a sequential scan.
    scan.launch(cl::NDRange(1), cl::NDRange(1), n);
    const noc::LaunchShape sh = k.shape(cl::NDRange(n), cl::NDRange(lp.adam_local));
    k.launch(sh.global, sh.local, n);
}
