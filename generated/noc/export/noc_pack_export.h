
#ifndef NOC_PACK_EXPORT_H
#define NOC_PACK_EXPORT_H

#ifdef NOC_PACK_STATIC_DEFINE
#  define NOC_PACK_EXPORT
#  define NOC_PACK_NO_EXPORT
#else
#  ifndef NOC_PACK_EXPORT
#    ifdef noc_pack_EXPORTS
        /* We are building this library */
#      define NOC_PACK_EXPORT 
#    else
        /* We are using this library */
#      define NOC_PACK_EXPORT 
#    endif
#  endif

#  ifndef NOC_PACK_NO_EXPORT
#    define NOC_PACK_NO_EXPORT 
#  endif
#endif

#ifndef NOC_PACK_DEPRECATED
#  define NOC_PACK_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_PACK_DEPRECATED_EXPORT
#  define NOC_PACK_DEPRECATED_EXPORT NOC_PACK_EXPORT NOC_PACK_DEPRECATED
#endif

#ifndef NOC_PACK_DEPRECATED_NO_EXPORT
#  define NOC_PACK_DEPRECATED_NO_EXPORT NOC_PACK_NO_EXPORT NOC_PACK_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_PACK_NO_DEPRECATED
#    define NOC_PACK_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_PACK_EXPORT_H */
