# unbolt::tools
