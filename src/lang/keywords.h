/* keywords.h — lang stage: the one list of reserved words and directives.
 * Each K(NAME, "spelling") / X(NAME, "spelling") entry generates an enum member (TOK_NAME or
 * DIR_NAME) and the name table used by the lexer and by diagnostics, so the
 * two can never drift apart.  grammar/povtrace.ebnf uses these spellings. */
#ifndef PT_LANG_KEYWORDS_H
#define PT_LANG_KEYWORDS_H

/* Reserved words (alphabetical). */
#define PT_KEYWORDS(K) \
    K(ABS, "abs") K(ACOS, "acos") K(ADC_BAILOUT, "adc_bailout") \
    K(AMBIENT, "ambient") K(AMBIENT_LIGHT, "ambient_light") K(ANGLE, "angle") \
    K(AREA_LIGHT, "area_light") K(ASIN, "asin") K(ASSUMED_GAMMA, "assumed_gamma") \
    K(ATAN, "atan") K(ATAN2, "atan2") K(BACKGROUND, "background") K(BLUE, "blue") \
    K(BOX, "box") K(BRILLIANCE, "brilliance") K(CAMERA, "camera") K(CEIL, "ceil") \
    K(CHECKER, "checker") K(CLOCK, "clock") K(COLOR, "color") K(COLOUR, "colour") \
    K(CONSERVE_ENERGY, "conserve_energy") K(COS, "cos") K(CRAND, "crand") K(DEGREES, "degrees") \
    K(DIFFUSE, "diffuse") K(DIRECTION, "direction") \
    K(DOUBLE_ILLUMINATE, "double_illuminate") K(EMISSION, "emission") K(EXP, "exp") \
    K(FADE_DISTANCE, "fade_distance") K(FADE_POWER, "fade_power") K(FALLOFF, "falloff") \
    K(FALSE, "false") K(FILTER, "filter") K(FINISH, "finish") K(FLOOR, "floor") \
    K(FRESNEL, "fresnel") K(GLOBAL_SETTINGS, "global_settings") K(GRAY, "gray") \
    K(GREEN, "green") K(HOLLOW, "hollow") K(IMAGE_HEIGHT, "image_height") \
    K(IMAGE_WIDTH, "image_width") K(INT, "int") K(INTERIOR, "interior") \
    K(INVERSE, "inverse") K(IOR, "ior") K(LIGHT_SOURCE, "light_source") \
    K(LN, "ln") K(LOCATION, "location") K(LOG, "log") K(LOOK_AT, "look_at") \
    K(MATRIX, "matrix") K(MAX, "max") K(MAX_TRACE_LEVEL, "max_trace_level") \
    K(METALLIC, "metallic") K(MIN, "min") K(MOD, "mod") K(NO, "no") \
    K(NO_IMAGE, "no_image") K(NO_REFLECTION, "no_reflection") K(NO_SHADOW, "no_shadow") \
    K(OBJECT, "object") K(OFF, "off") K(ON, "on") K(ORTHOGRAPHIC, "orthographic") \
    K(PARALLEL, "parallel") K(PERSPECTIVE, "perspective") K(PHONG, "phong") \
    K(PHONG_SIZE, "phong_size") K(PI, "pi") K(PIGMENT, "pigment") K(PLANE, "plane") \
    K(POINT_AT, "point_at") K(POW, "pow") K(RADIANS, "radians") K(RED, "red") \
    K(REFLECTION, "reflection") K(RGB, "rgb") K(RGBF, "rgbf") K(RGBFT, "rgbft") \
    K(RGBT, "rgbt") K(RIGHT, "right") K(ROTATE, "rotate") K(ROUGHNESS, "roughness") \
    K(SCALE, "scale") K(SHADOWLESS, "shadowless") K(SIN, "sin") K(SKY, "sky") \
    K(SPECULAR, "specular") K(SPHERE, "sphere") K(SPOTLIGHT, "spotlight") \
    K(SQRT, "sqrt") K(SRGB, "srgb") K(SRGBF, "srgbf") K(SRGBFT, "srgbft") \
    K(SRGBT, "srgbt") K(T, "t") K(TAN, "tan") K(TEXTURE, "texture") \
    K(TRANSFORM, "transform") K(TRANSLATE, "translate") K(TRANSMIT, "transmit") \
    K(TRUE, "true") K(U, "u") K(UP, "up") K(V, "v") K(VCROSS, "vcross") \
    K(VDOT, "vdot") K(VERSION, "version") K(VLENGTH, "vlength") \
    K(VNORMALIZE, "vnormalize") K(VROTATE, "vrotate") K(X, "x") K(Y, "y") \
    K(YES, "yes") K(Z, "z") \
    /* CSG, its modifiers and the primitives of issue 3 */ \
    K(BOUNDED_BY, "bounded_by") K(CLIPPED_BY, "clipped_by") K(CONE, "cone") \
    K(CYLINDER, "cylinder") K(DIFFERENCE, "difference") K(DISC, "disc") \
    K(INTERSECTION, "intersection") K(MERGE, "merge") K(OPEN, "open") \
    K(POLYGON, "polygon") K(SMOOTH_TRIANGLE, "smooth_triangle") K(STURM, "sturm") \
    K(TORUS, "torus") K(TRIANGLE, "triangle") K(UNION, "union") \
    /* scene-language built-ins (issue 4) */ \
    K(APPEND, "append") K(ARRAY, "array") K(ASC, "asc") K(BITWISE_AND, "bitwise_and") \
    K(BITWISE_OR, "bitwise_or") K(BITWISE_XOR, "bitwise_xor") K(CHR, "chr") \
    K(CLOCK_DELTA, "clock_delta") K(CLOCK_ON, "clock_on") K(CONCAT, "concat") K(DEFINED, "defined") \
    K(DIMENSION_SIZE, "dimension_size") K(DIMENSIONS, "dimensions") K(DIV, "div") \
    K(FILE_EXISTS, "file_exists") K(FRAME_NUMBER, "frame_number") K(FUNCTION, "function") \
    K(RAND, "rand") K(READ, "read") K(SEED, "seed") K(SELECT, "select") K(STR, "str") \
    K(STRCMP, "strcmp") K(STRLEN, "strlen") K(STRLWR, "strlwr") K(STRUPR, "strupr") \
    K(SUBSTR, "substr") K(VAL, "val") K(VAXIS_ROTATE, "vaxis_rotate") K(MIN_EXTENT, "min_extent") K(MAX_EXTENT, "max_extent") K(VSTR, "vstr") \
    K(VTURBULENCE, "vturbulence") K(WRITE, "write") K(SINH, "sinh") K(COSH, "cosh") \
    K(TANH, "tanh") K(ASINH, "asinh") K(ACOSH, "acosh") K(ATANH, "atanh") \
    K(CAUSTICS, "caustics") K(DISPERSION, "dispersion") \
    K(DISPERSION_SAMPLES, "dispersion_samples") K(FADE_COLOR, "fade_color") \
    K(FADE_COLOUR, "fade_colour") \
    /* bicubic_patch (issue 5) */ \
    K(BICUBIC_PATCH, "bicubic_patch") K(FLATNESS, "flatness") K(TYPE, "type") \
    K(U_STEPS, "u_steps") K(V_STEPS, "v_steps") K(ACCURACY, "accuracy") K(EXACT, "exact") \
    /* povtrace extension (its items degree, knots_u, knots_v, control_points \
     * are words only inside it, see src/lang/patch.c) */ \
    K(BSPLINE_PATCH, "bspline_patch") \
    /* mesh and mesh2 (issue 5) */ \
    K(MESH, "mesh") K(MESH2, "mesh2") K(INSIDE_VECTOR, "inside_vector") \
    K(HIERARCHY, "hierarchy") K(VERTEX_VECTORS, "vertex_vectors") \
    K(NORMAL_VECTORS, "normal_vectors") K(UV_VECTORS, "uv_vectors") \
    K(TEXTURE_LIST, "texture_list") K(FACE_INDICES, "face_indices") \
    K(NORMAL_INDICES, "normal_indices") K(UV_INDICES, "uv_indices") \
    /* lights and quadric (issue 7) */ \
    K(RADIUS, "radius") K(TIGHTNESS, "tightness") K(ADAPTIVE, "adaptive") \
    K(JITTER, "jitter") K(CIRCULAR, "circular") K(ORIENT, "orient") \
    K(AREA_ILLUMINATION, "area_illumination") K(MEDIA_INTERACTION, "media_interaction") \
    K(MEDIA_ATTENUATION, "media_attenuation") K(QUADRIC, "quadric") \
    /* patterns, colour maps, sky_sphere, fog (issue 7) */ \
    K(AGATE, "agate") K(AGATE_TURB, "agate_turb") K(MATERIAL, "material") K(NORMAL, "normal") \
    K(BOZO, "bozo") K(COLOR_MAP, "color_map") K(COLOUR_MAP, "colour_map") \
    K(DISTANCE, "distance") K(FOG, "fog") K(FOG_ALT, "fog_alt") \
    K(FOG_OFFSET, "fog_offset") K(FOG_TYPE, "fog_type") K(FREQUENCY, "frequency") \
    K(GRADIENT, "gradient") K(GRANITE, "granite") K(LAMBDA, "lambda") \
    K(LEOPARD, "leopard") K(MARBLE, "marble") K(OCTAVES, "octaves") K(OMEGA, "omega") \
    K(ONION, "onion") K(PHASE, "phase") K(PIGMENT_MAP, "pigment_map") \
    K(RADIAL, "radial") K(RAMP_WAVE, "ramp_wave") K(SINE_WAVE, "sine_wave") \
    K(SKY_SPHERE, "sky_sphere") K(SPIRAL1, "spiral1") K(SPOTTED, "spotted") \
    K(TRIANGLE_WAVE, "triangle_wave") K(TURB_DEPTH, "turb_depth") \
    K(TURBULENCE, "turbulence") K(WOOD, "wood") \
    /* radiosity (issue 7) */ \
    K(RADIOSITY, "radiosity") K(ALWAYS_SAMPLE, "always_sample") \
    K(BRIGHTNESS, "brightness") K(COUNT, "count") K(ERROR_BOUND, "error_bound") \
    K(GRAY_THRESHOLD, "gray_threshold") K(LOW_ERROR_FACTOR, "low_error_factor") \
    K(MAX_SAMPLE, "max_sample") K(MAXIMUM_REUSE, "maximum_reuse") \
    K(MINIMUM_REUSE, "minimum_reuse") K(NEAREST_COUNT, "nearest_count") \
    K(NO_RADIOSITY, "no_radiosity") K(PRETRACE_START, "pretrace_start") \
    K(PRETRACE_END, "pretrace_end") K(RECURSION_LIMIT, "recursion_limit") \
    K(SUBSURFACE, "subsurface") \
    /* uv mapping and image maps (issue 5) */ \
    K(UV_MAPPING, "uv_mapping") K(IMAGE_MAP, "image_map") K(MAP_TYPE, "map_type") \
    K(ONCE, "once") K(INTERPOLATE, "interpolate") K(ALL, "all") \
    K(PREMULTIPLIED, "premultiplied") K(GAMMA, "gamma") K(PNG, "png") K(PPM, "ppm") \
    K(PGM, "pgm") K(GIF, "gif") K(TGA, "tga") K(JPEG, "jpeg") K(TIFF, "tiff") \
    K(EXR, "exr") K(HDR, "hdr") K(IFF, "iff") K(SYS, "sys")

/* Words that may follow '#'.  Those not implemented give a clear
 * "'#while' is not supported yet" error when met. */
#define PT_DIRECTIVES(X) \
    X(BREAK, "break") X(CASE, "case") X(DEBUG, "debug") X(DECLARE, "declare") \
    X(DEFAULT, "default") X(ELSE, "else") X(ELSEIF, "elseif") X(END, "end") \
    X(ERROR, "error") X(FCLOSE, "fclose") X(FOPEN, "fopen") X(FOR, "for") \
    X(IF, "if") X(IFDEF, "ifdef") X(IFNDEF, "ifndef") X(INCLUDE, "include") \
    X(LOCAL, "local") X(MACRO, "macro") X(RANGE, "range") X(READ, "read") \
    X(RENDER, "render") X(STATISTICS, "statistics") X(SWITCH, "switch") \
    X(UNDEF, "undef") X(VERSION, "version") X(WARNING, "warning") \
    X(WHILE, "while") X(WRITE, "write")

/* POV-Ray words not implemented yet: met anywhere, they give "'union' is
 * not supported yet" instead of a confusing syntax error. */
#define PT_UNSUPPORTED(X) \
    X("aperture") \
    X("average") X("blob") X("blur_samples") \
    X("boxed") X("brick") X("bump_map") X("bumps") \
    X("confidence") X("crackle") \
    X("cubic") X("cylindrical") \
    X("dents") \
    X("fisheye") \
    X("focal_point") \
    X("height_field") X("hexagon") X("interior_texture") \
    X("irid") X("isosurface") \
    X("julia_fractal") X("lathe") X("lemon") \
    X("looks_like") X("mandel") X("material_map") \
    X("media") \
    X("normal_map") \
    X("omnimax") X("ovus") X("panoramic") \
    X("parametric") X("photons") X("planar") X("poly") \
    X("prism") X("projected_through") X("quartic") \
    X("quick_color") X("rainbow") \
    X("ripples") \
    X("sor") X("sphere_sweep") X("spherical") \
    X("spline") \
    X("superellipsoid") X("text") X("texture_map") \
    X("ultra_wide_angle") X("variance") \
    X("warp") X("waves") X("wrinkles")

#endif /* PT_LANG_KEYWORDS_H */
