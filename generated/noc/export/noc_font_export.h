
#ifndef NOC_FONT_EXPORT_H
#define NOC_FONT_EXPORT_H

#ifdef NOC_FONT_STATIC_DEFINE
#  define NOC_FONT_EXPORT
#  define NOC_FONT_NO_EXPORT
#else
#  ifndef NOC_FONT_EXPORT
#    ifdef noc_font_EXPORTS
        /* We are building this library */
#      define NOC_FONT_EXPORT 
#    else
        /* We are using this library */
#      define NOC_FONT_EXPORT 
#    endif
#  endif

#  ifndef NOC_FONT_NO_EXPORT
#    define NOC_FONT_NO_EXPORT 
#  endif
#endif

#ifndef NOC_FONT_DEPRECATED
#  define NOC_FONT_DEPRECATED __attribute__ ((__deprecated__))
#endif

#ifndef NOC_FONT_DEPRECATED_EXPORT
#  define NOC_FONT_DEPRECATED_EXPORT NOC_FONT_EXPORT NOC_FONT_DEPRECATED
#endif

#ifndef NOC_FONT_DEPRECATED_NO_EXPORT
#  define NOC_FONT_DEPRECATED_NO_EXPORT NOC_FONT_NO_EXPORT NOC_FONT_DEPRECATED
#endif

#if 0 /* DEFINE_NO_DEPRECATED */
#  ifndef NOC_FONT_NO_DEPRECATED
#    define NOC_FONT_NO_DEPRECATED
#  endif
#endif

#endif /* NOC_FONT_EXPORT_H */
