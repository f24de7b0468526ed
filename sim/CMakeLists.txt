# unbolt::sim
