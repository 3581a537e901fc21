
#ifndef NOC_BASE_EXPORT_H
#define NOC_BASE_EXPORT_H

#ifdef NOC_BASE_STATIC_DEFINE
#  define NOC_BASE_EXPORT
#  define NOC_BASE_NO_EXPORT
#else
#  ifndef NOC_BASE_EXPORT
#    ifdef noc_base_EXPORTS
        /* We are building this library */
#      define NOC_BASE_EXPORT 
#    else
        /* We are using this library */
#      define NOC_BASE_EXPORT 
#    endif
#  endif

#  ifndef NOC_BASE_NO_EXPORT
#    define NOC_BASE_NO_EXPORT 
#  endif
#endif

#ifndef NOC_BASE_DEPRECATED
#  define NOC_BASE_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_BASE_DEPRECATED_EXPORT
#  define NOC_BASE_DEPRECATED_EXPORT NOC_BASE_EXPORT NOC_BASE_DEPRECATED
#endif

#ifndef NOC_BASE_DEPRECATED_NO_EXPORT
#  define NOC_BASE_DEPRECATED_NO_EXPORT NOC_BASE_NO_EXPORT NOC_BASE_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_BASE_NO_DEPRECATED
#    define NOC_BASE_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_BASE_EXPORT_H */
