# unbolt::baselines
