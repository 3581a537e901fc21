
#ifndef NOC_CAPI_EXPORT_H
#define NOC_CAPI_EXPORT_H

#ifdef NOC_CAPI_STATIC_DEFINE
#  define NOC_CAPI_EXPORT
#  define NOC_CAPI_NO_EXPORT
#else
#  ifndef NOC_CAPI_EXPORT
#    ifdef noc_capi_EXPORTS
        /* We are building this library */
#      define NOC_CAPI_EXPORT 
#    else
        /* We are using this library */
#      define NOC_CAPI_EXPORT 
#    endif
#  endif

#  ifndef NOC_CAPI_NO_EXPORT
#    define NOC_CAPI_NO_EXPORT 
#  endif
#endif

#ifndef NOC_CAPI_DEPRECATED
#  define NOC_CAPI_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_CAPI_DEPRECATED_EXPORT
#  define NOC_CAPI_DEPRECATED_EXPORT NOC_CAPI_EXPORT NOC_CAPI_DEPRECATED
#endif

#ifndef NOC_CAPI_DEPRECATED_NO_EXPORT
#  define NOC_CAPI_DEPRECATED_NO_EXPORT NOC_CAPI_NO_EXPORT NOC_CAPI_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_CAPI_NO_DEPRECATED
#    define NOC_CAPI_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_CAPI_EXPORT_H */
