
#ifndef NOC_CORE_EXPORT_H
#define NOC_CORE_EXPORT_H

#ifdef NOC_CORE_STATIC_DEFINE
#  define NOC_CORE_EXPORT
#  define NOC_CORE_NO_EXPORT
#else
#  ifndef NOC_CORE_EXPORT
#    ifdef noc_core_EXPORTS
        /* We are building this library */
#      define NOC_CORE_EXPORT 
#    else
        /* We are using this library */
#      define NOC_CORE_EXPORT 
#    endif
#  endif

#  ifndef NOC_CORE_NO_EXPORT
#    define NOC_CORE_NO_EXPORT 
#  endif
#endif

#ifndef NOC_CORE_DEPRECATED
#  define NOC_CORE_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_CORE_DEPRECATED_EXPORT
#  define NOC_CORE_DEPRECATED_EXPORT NOC_CORE_EXPORT NOC_CORE_DEPRECATED
#endif

#ifndef NOC_CORE_DEPRECATED_NO_EXPORT
#  define NOC_CORE_DEPRECATED_NO_EXPORT NOC_CORE_NO_EXPORT NOC_CORE_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_CORE_NO_DEPRECATED
#    define NOC_CORE_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_CORE_EXPORT_H */
