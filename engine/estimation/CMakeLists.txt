# terrace_estimation (being written)
