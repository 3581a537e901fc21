// Adam (Kingma and Ba), the optimiser of every model noc trains: the NOC's adam_step
// (model/train.cl), the baselines' flat parameter blocks (adam_flat_step below) and the edit's
// texels (feedback/feedback.cl's texel_adam) share one update. Needs no model configuration.
// Twin: ref_adam_step in src/noc/model/model_reference.cpp.

// One parameter's step: updates the moments *m and *v with gradient g and returns the new value
// of p. s holds this step's learning rate, the constants and the bias corrections.
__attribute__((always_inline)) float noc_adam_update(float p, float g, __global float* m,
                                                     __global float* v, const NocAdamStep s) {
    float mm = s.beta1 * *m + (1.0f - s.beta1) * g;
    float vv = s.beta2 * *v + (1.0f - s.beta2) * g * g;
    *m = mm;
    *v = vv;
    return p - s.lr * (mm / s.bias1) / (sqrt(vv / s.bias2) + s.eps);
}

// Adam over `models` flat blocks of `per_model` parameters. Gradients come in `chunks` blocks
// per model (Gr[(model * chunks + k) * per_model + j]: work-items that each own a block, so
// that no float atomics are needed), summed here in a fixed order and zeroed for the next step.
__kernel void adam_flat_step(__global float* P, __global float* M, __global float* V,
                             __global float* Gr, uint per_model, uint models, uint chunks,
                             const NocAdamStep s) {
    uint i = get_global_id(0);
    if (i >= per_model * models) return;
    uint model = i / per_model, j = i % per_model;
    float g = 0.0f;
    for (uint k = 0; k < chunks; ++k) {
        uint at = (model * chunks + k) * per_model + j;
        g += Gr[at];
        Gr[at] = 0.0f;
    }
    P[i] = noc_adam_update(P[i], g, M + i, V + i, s);
}
