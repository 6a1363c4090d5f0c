"""The engine: the backend's kernels, the table of quantities (the dispatch), the one chunk loop
that runs a quantity over a batch, the input and pose checks, the model's validity, the memory
estimates, the result pool, and the consistency of a parameter set. It knows no force
distribution, motion or figure."""
