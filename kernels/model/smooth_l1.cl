// The loss of training and of image feedback; needs no model configuration. Twin: ref_smooth_l1 in
// src/noc/model/model_reference.cpp.

// Smooth L1 (Huber with the 1/beta scaling of PyTorch): value and derivative in e.
__attribute__((always_inline)) float noc_smooth_l1(float e, float beta, float* grad) {
    float ae = fabs(e);
    if (ae < beta) {
        *grad = e / beta;
        return 0.5f * e * e / beta;
    }
    *grad = e > 0.0f ? 1.0f : -1.0f;
    return ae - 0.5f * beta;
}
