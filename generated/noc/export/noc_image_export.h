
#ifndef NOC_IMAGE_EXPORT_H
#define NOC_IMAGE_EXPORT_H

#ifdef NOC_IMAGE_STATIC_DEFINE
#  define NOC_IMAGE_EXPORT
#  define NOC_IMAGE_NO_EXPORT
#else
#  ifndef NOC_IMAGE_EXPORT
#    ifdef noc_image_EXPORTS
        /* We are building this library */
#      define NOC_IMAGE_EXPORT 
#    else
        /* We are using this library */
#      define NOC_IMAGE_EXPORT 
#    endif
#  endif

#  ifndef NOC_IMAGE_NO_EXPORT
#    define NOC_IMAGE_NO_EXPORT 
#  endif
#endif

#ifndef NOC_IMAGE_DEPRECATED
#  define NOC_IMAGE_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_IMAGE_DEPRECATED_EXPORT
#  define NOC_IMAGE_DEPRECATED_EXPORT NOC_IMAGE_EXPORT NOC_IMAGE_DEPRECATED
#endif

#ifndef NOC_IMAGE_DEPRECATED_NO_EXPORT
#  define NOC_IMAGE_DEPRECATED_NO_EXPORT NOC_IMAGE_NO_EXPORT NOC_IMAGE_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_IMAGE_NO_DEPRECATED
#    define NOC_IMAGE_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_IMAGE_EXPORT_H */
