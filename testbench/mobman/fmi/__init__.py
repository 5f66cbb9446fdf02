"""Finding, loading and calling FMUs: the model descriptions, one instance through fmpy (either
edition), the compiled executor of a call schedule and the shipped files' sizes. Nothing here
knows the paper's scenario."""
