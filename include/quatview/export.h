// quatview/export.h: QUATVIEW_API marks what quatview's libraries export. Everything else in them is
// compiled with -fvisibility=hidden, so a shared build exports exactly the declarations marked here (ELF
// visibility; GCC and Clang). In a static build the mark changes nothing for the program that links it.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define QUATVIEW_API __attribute__((visibility("default")))
#else
#define QUATVIEW_API
#endif
