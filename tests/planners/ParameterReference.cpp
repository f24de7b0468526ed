// Prints docs/parameters.md, MabRrt's parameter reference generated from planners/mabrrt/ParamTable.h
// (the parameters_md target writes it; TestMabRrtParams fails when the file is stale).
#include <cstdio>

#include "planners/MabRrtParams.h"

int main() {
    std::fputs(unbolt::planners::mabRrtParameterReference().c_str(), stdout);
    return 0;
}
