#pragma once
// How the apps layer's out-of-line functions are defined. Header-only (the default): `inline`,
// in every unit that includes them. With PCAPRM_SEPARATE_COMPILATION: declared by the headers,
// defined once by the unit that includes their impl/*.ipp (CMake's pcaprm_instances for the
// project's programs), so a program's other units neither analyse nor compile them.
#ifdef PCAPRM_SEPARATE_COMPILATION
#define PCAPRM_APPS_INLINE
#else
#define PCAPRM_APPS_INLINE inline
#endif
