#include "PlanHelpers.h"
