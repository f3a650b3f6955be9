#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

/* Standard header file to define the argument types of the functions of the
   Functional Mock-up Interface 2.0 (reproduced from the FMI 2.0 standard).

   Copyright (C) 2008-2011 MODELISAR consortium,
                 2012-2013 Modelica Association Project "FMI"
   All rights reserved.
   This file is licensed by the copyright holders under the 2-Clause BSD
   License (https://opensource.org/licenses/BSD-2-Clause). */

#define fmi2TypesPlatform "default"

typedef void*           fmi2Component;
typedef void*           fmi2ComponentEnvironment;
typedef void*           fmi2FMUstate;
typedef unsigned int    fmi2ValueReference;
typedef double          fmi2Real;
typedef int             fmi2Integer;
typedef int             fmi2Boolean;
typedef char            fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char            fmi2Byte;

#define fmi2True  1
#define fmi2False 0

#endif /* fmi2TypesPlatform_h */
