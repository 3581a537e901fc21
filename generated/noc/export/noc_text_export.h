
#ifndef NOC_TEXT_EXPORT_H
#define NOC_TEXT_EXPORT_H

#ifdef NOC_TEXT_STATIC_DEFINE
#  define NOC_TEXT_EXPORT
#  define NOC_TEXT_NO_EXPORT
#else
#  ifndef NOC_TEXT_EXPORT
#    ifdef noc_text_EXPORTS
        /* We are building this library */
#      define NOC_TEXT_EXPORT 
#    else
        /* We are using this library */
#      define NOC_TEXT_EXPORT 
#    endif
#  endif

#  ifndef NOC_TEXT_NO_EXPORT
#    define NOC_TEXT_NO_EXPORT 
#  endif
#endif

#ifndef NOC_TEXT_DEPRECATED
#  define NOC_TEXT_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_TEXT_DEPRECATED_EXPORT
#  define NOC_TEXT_DEPRECATED_EXPORT NOC_TEXT_EXPORT NOC_TEXT_DEPRECATED
#endif

#ifndef NOC_TEXT_DEPRECATED_NO_EXPORT
#  define NOC_TEXT_DEPRECATED_NO_EXPORT NOC_TEXT_NO_EXPORT NOC_TEXT_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_TEXT_NO_DEPRECATED
#    define NOC_TEXT_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_TEXT_EXPORT_H */
