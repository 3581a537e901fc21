
#ifndef NOC_ATLAS_EXPORT_H
#define NOC_ATLAS_EXPORT_H

#ifdef NOC_ATLAS_STATIC_DEFINE
#  define NOC_ATLAS_EXPORT
#  define NOC_ATLAS_NO_EXPORT
#else
#  ifndef NOC_ATLAS_EXPORT
#    ifdef noc_atlas_EXPORTS
        /* We are building this library */
#      define NOC_ATLAS_EXPORT 
#    else
        /* We are using this library */
#      define NOC_ATLAS_EXPORT 
#    endif
#  endif

#  ifndef NOC_ATLAS_NO_EXPORT
#    define NOC_ATLAS_NO_EXPORT 
#  endif
#endif

#ifndef NOC_ATLAS_DEPRECATED
#  define NOC_ATLAS_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_ATLAS_DEPRECATED_EXPORT
#  define NOC_ATLAS_DEPRECATED_EXPORT NOC_ATLAS_EXPORT NOC_ATLAS_DEPRECATED
#endif

#ifndef NOC_ATLAS_DEPRECATED_NO_EXPORT
#  define NOC_ATLAS_DEPRECATED_NO_EXPORT NOC_ATLAS_NO_EXPORT NOC_ATLAS_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_ATLAS_NO_DEPRECATED
#    define NOC_ATLAS_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_ATLAS_EXPORT_H */
