#ifndef fmi2Functions_h
#define fmi2Functions_h

/* Prototypes of the functions of the Functional Mock-up Interface 2.0
   (reproduced from the FMI 2.0 standard, without the FMI2_FUNCTION_PREFIX
   machinery for source-code FMUs: binary FMUs export the plain names).

   Copyright (C) 2008-2011 MODELISAR consortium,
                 2012-2013 Modelica Association Project "FMI"
   All rights reserved.
   This file is licensed by the copyright holders under the 2-Clause BSD
   License (https://opensource.org/licenses/BSD-2-Clause). */

#include "fmi2TypesPlatform.h"
#include "fmi2FunctionTypes.h"
#include <stdlib.h>

#ifdef __cplusplus
extern "C" {
#endif

#define fmi2Version "2.0"

fmi2GetTypesPlatformTYPE         fmi2GetTypesPlatform;
fmi2GetVersionTYPE               fmi2GetVersion;
fmi2SetDebugLoggingTYPE          fmi2SetDebugLogging;
fmi2InstantiateTYPE              fmi2Instantiate;
fmi2FreeInstanceTYPE             fmi2FreeInstance;
fmi2SetupExperimentTYPE          fmi2SetupExperiment;
fmi2EnterInitializationModeTYPE  fmi2EnterInitializationMode;
fmi2ExitInitializationModeTYPE   fmi2ExitInitializationMode;
fmi2TerminateTYPE                fmi2Terminate;
fmi2ResetTYPE                    fmi2Reset;
fmi2GetRealTYPE                  fmi2GetReal;
fmi2GetIntegerTYPE               fmi2GetInteger;
fmi2GetBooleanTYPE               fmi2GetBoolean;
fmi2GetStringTYPE                fmi2GetString;
fmi2SetRealTYPE                  fmi2SetReal;
fmi2SetIntegerTYPE               fmi2SetInteger;
fmi2SetBooleanTYPE               fmi2SetBoolean;
fmi2SetStringTYPE                fmi2SetString;
fmi2GetFMUstateTYPE              fmi2GetFMUstate;
fmi2SetFMUstateTYPE              fmi2SetFMUstate;
fmi2FreeFMUstateTYPE             fmi2FreeFMUstate;
fmi2SerializedFMUstateSizeTYPE   fmi2SerializedFMUstateSize;
fmi2SerializeFMUstateTYPE        fmi2SerializeFMUstate;
fmi2DeSerializeFMUstateTYPE      fmi2DeSerializeFMUstate;
fmi2GetDirectionalDerivativeTYPE fmi2GetDirectionalDerivative;
fmi2SetRealInputDerivativesTYPE  fmi2SetRealInputDerivatives;
fmi2GetRealOutputDerivativesTYPE fmi2GetRealOutputDerivatives;
fmi2DoStepTYPE                   fmi2DoStep;
fmi2CancelStepTYPE               fmi2CancelStep;
fmi2GetStatusTYPE                fmi2GetStatus;
fmi2GetRealStatusTYPE            fmi2GetRealStatus;
fmi2GetIntegerStatusTYPE         fmi2GetIntegerStatus;
fmi2GetBooleanStatusTYPE         fmi2GetBooleanStatus;
fmi2GetStringStatusTYPE          fmi2GetStringStatus;

#ifdef __cplusplus
}
#endif

#endif /* fmi2Functions_h */
