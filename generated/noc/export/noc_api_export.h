
#ifndef NOC_API_EXPORT_H
#define NOC_API_EXPORT_H

#ifdef NOC_API_STATIC_DEFINE
#  define NOC_API_EXPORT
#  define NOC_API_NO_EXPORT
#else
#  ifndef NOC_API_EXPORT
#    ifdef noc_api_EXPORTS
        /* We are building this library */
#      define NOC_API_EXPORT 
#    else
        /* We are using this library */
#      define NOC_API_EXPORT 
#    endif
#  endif

#  ifndef NOC_API_NO_EXPORT
#    define NOC_API_NO_EXPORT 
#  endif
#endif

#ifndef NOC_API_DEPRECATED
#  define NOC_API_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_API_DEPRECATED_EXPORT
#  define NOC_API_DEPRECATED_EXPORT NOC_API_EXPORT NOC_API_DEPRECATED
#endif

#ifndef NOC_API_DEPRECATED_NO_EXPORT
#  define NOC_API_DEPRECATED_NO_EXPORT NOC_API_NO_EXPORT NOC_API_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_API_NO_DEPRECATED
#    define NOC_API_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_API_EXPORT_H */
