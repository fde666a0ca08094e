# The locales' catalogs and fonts, made from po/ at build time into
# ${CMAKE_BINARY_DIR}/locale/ (the desktop app reads them there; the site
# copies them to i18n/ and fonts/):
#   <locale>.json   the catalog (scripts/i18n/po_to_catalog.mjs, via msgfmt)
#   en-XA.json      the pseudo-locale, generated from the template
#   locales.json    what the language switch lists, with completeness
#   fonts/<locale>.ttf  the glyphs the catalog uses and the UI font lacks:
#                   Hangul from Nanum Gothic (fonts-nanum), the pseudo-locale's
#                   accented Latin from DejaVu Sans; an English visit loads none
find_program(SPLINELAB_NODE NAMES node nodejs REQUIRED)
find_program(SPLINELAB_MSGFMT msgfmt REQUIRED)
find_program(PYFTSUBSET pyftsubset REQUIRED)
set(locale_dir "${CMAKE_BINARY_DIR}/locale")
set(i18n_scripts "${PROJECT_SOURCE_DIR}/scripts/i18n/po_to_catalog.mjs" "${PROJECT_SOURCE_DIR}/scripts/i18n/mo.mjs"
  "${PROJECT_SOURCE_DIR}/scripts/i18n/pseudo_locale.mjs")
set(pot "${PROJECT_SOURCE_DIR}/po/splinelab.pot")
file(GLOB locale_po CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/po/*.po")
set(subset_options --layout-features= --no-hinting --desubroutinize --drop-tables+=FFTM,GDEF,GPOS,GSUB,kern,name,post)

# Which registry font draws each locale's script beyond what the UI font's
# subset has: Nanum Gothic (fonts-nanum) for Korean; DejaVu Sans, which the
# UI font is cut from, for every other locale (Latin, Greek, Cyrillic).
set(default_locale_font "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
set(font_for_ko "/usr/share/fonts/truetype/nanum/NanumGothic.ttf")

set(catalog_outputs "")
set(locale_args "")
macro(splinelab_locale_font locale)
  if(NOT DEFINED font_for_${locale})
    set(font_for_${locale} "${default_locale_font}")
  endif()
  set(font_${locale}_out "${locale_dir}/fonts/${locale}.ttf")
  add_custom_command(OUTPUT "${font_${locale}_out}"
    COMMAND "${PYFTSUBSET}" "${font_for_${locale}}" "--output-file=${font_${locale}_out}"
            "--text-file=${locale_dir}/${locale}.glyphs" ${subset_options}
    DEPENDS "${locale_dir}/${locale}.json" "${font_for_${locale}}"
    COMMENT "Subsetting the ${locale} font")
  list(APPEND catalog_outputs "${font_${locale}_out}")
endmacro()

foreach(po ${locale_po})
  get_filename_component(locale "${po}" NAME_WE)
  add_custom_command(OUTPUT "${locale_dir}/${locale}.json" "${locale_dir}/${locale}.glyphs"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${locale_dir}/fonts"
    COMMAND "${SPLINELAB_NODE}" "${PROJECT_SOURCE_DIR}/scripts/i18n/po_to_catalog.mjs" --po "${po}"
            --out "${locale_dir}/${locale}.json" --glyphs "${locale_dir}/${locale}.glyphs" --glyphs-from 0x100
    DEPENDS "${po}" ${i18n_scripts}
    COMMENT "Compiling the ${locale} catalog")
  list(APPEND catalog_outputs "${locale_dir}/${locale}.json")
  list(APPEND locale_args "${locale}=${po}")
  splinelab_locale_font(${locale})
endforeach()

add_custom_command(OUTPUT "${locale_dir}/en-XA.json" "${locale_dir}/en-XA.glyphs"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${locale_dir}/fonts"
  COMMAND "${SPLINELAB_NODE}" "${PROJECT_SOURCE_DIR}/scripts/i18n/po_to_catalog.mjs" --pseudo --pot "${pot}"
          --out "${locale_dir}/en-XA.json" --glyphs "${locale_dir}/en-XA.glyphs" --glyphs-from 0x100
  DEPENDS "${pot}" ${i18n_scripts}
  COMMENT "Making the pseudo-locale en-XA")
list(APPEND catalog_outputs "${locale_dir}/en-XA.json")
splinelab_locale_font(en-XA)

add_custom_command(OUTPUT "${locale_dir}/locales.json"
  COMMAND "${SPLINELAB_NODE}" "${PROJECT_SOURCE_DIR}/scripts/i18n/po_to_catalog.mjs" --locales --pot "${pot}"
          --out "${locale_dir}/locales.json" ${locale_args}
  DEPENDS "${pot}" ${locale_po} ${i18n_scripts}
  COMMENT "Listing the locales")
list(APPEND catalog_outputs "${locale_dir}/locales.json")
add_custom_target(catalogs ALL DEPENDS ${catalog_outputs})
set(SPLINELAB_LOCALE_DIR "${locale_dir}" CACHE INTERNAL "Where the build puts the catalogs and locale fonts")
