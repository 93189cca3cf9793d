# terrace_dynamics (being written)
