# terrace_qp (being written)
