# Figures from a study's runs rather than its trials.csv: the board
# positions of the role exchanges the human initiated (thesis Figure 3.22,
# from the blocks' events), and one run's force per axis with the role state
# shaded (Figure 3.5, from a --log CSV).

kInitiators <- c(human_takeover = "took control", human_handover = "handed over control")

read_exchange_events <- function(file) {
  lines <- readLines(file, warn = FALSE)
  lines <- lines[grepl("\"type\":\"role_exchange\"", lines, fixed = TRUE)]
  if (length(lines) == 0) return(NULL)
  ev <- lapply(lines, jsonlite::fromJSON)
  keep <- vapply(ev, function(e) !is.null(e$initiator) && e$initiator %in% names(kInitiators), TRUE)
  ev <- ev[keep]
  if (length(ev) == 0) return(NULL)
  data.frame(x = vapply(ev, `[[`, 0, "x"), z = vapply(ev, `[[`, 0, "z"),
             initiator = vapply(ev, `[[`, "", "initiator"))
}

# the level a block played: its run record's file, else the assets' level of
# that name (a study read on another machine)
block_level <- function(file) {
  rec <- jsonlite::fromJSON(readLines(file, n = 1, warn = FALSE))
  if (!is.null(rec$level_file) && file.exists(rec$level_file)) return(rec$level_file)
  guess <- file.path(analysis_dir, "..", "..", "assets", "levels", paste0(rec$game, ".json"))
  if (file.exists(guess)) guess else ""
}

study_exchanges <- function(dir, conditions) {
  files <- sort(Sys.glob(file.path(dir, "s*", "b*_evaluation_*.events.jsonl")))
  out <- list()
  level <- ""
  for (f in files) {
    cond <- sub("^b[0-9]+_evaluation_(.*)[.]events[.]jsonl$", "\\1", basename(f))
    if (!(cond %in% conditions)) next
    e <- read_exchange_events(f)
    if (is.null(e)) next
    e$condition <- cond
    out[[length(out) + 1]] <- e
    if (!nzchar(level)) level <- block_level(f)
  }
  list(events = if (length(out) > 0) do.call(rbind, out) else NULL, level = level)
}

level_layers <- function(level_file) {
  if (!nzchar(level_file)) return(list())
  lv <- jsonlite::fromJSON(level_file, simplifyVector = FALSE)
  w <- lv$board$width_u / 2
  h <- lv$board$depth_u / 2
  board <- data.frame(x = c(-w, w, w, -w), z = c(-h, -h, h, h))
  pits <- do.call(rbind, lapply(seq_along(lv$pits), function(i) {
    p <- lv$pits[[i]]$polygon_u
    data.frame(x = vapply(p, `[[`, 0, 1), z = vapply(p, `[[`, 0, 2), pit = i)
  }))
  angle <- seq(0, 2 * pi, length.out = 40)
  cyl <- do.call(rbind, lapply(seq_along(lv$cylinders), function(i) {
    c <- lv$cylinders[[i]]
    data.frame(x = c$centre_u[[1]] + c$radius_u * cos(angle),
               z = c$centre_u[[2]] + c$radius_u * sin(angle), cylinder = i)
  }))
  layers <- list(geom_polygon(data = board, aes(x, z), fill = "#fafafa", colour = "#333333", inherit.aes = FALSE))
  if (!is.null(pits)) {
    layers <- c(layers, list(geom_polygon(data = pits, aes(x, z, group = pit), fill = "#dddddd",
                                          colour = "#888888", inherit.aes = FALSE)))
  }
  if (!is.null(cyl)) {
    layers <- c(layers, list(geom_polygon(data = cyl, aes(x, z, group = cylinder), fill = "#74c476",
                                          colour = "#238b45", inherit.aes = FALSE)))
  }
  layers
}

exchange_positions_figure <- function(dir, study, tmp) {
  s <- study_exchanges(dir, setdiff(study$conditions, c("NG", "EC")))
  if (is.null(s$events)) return(NULL)
  e <- s$events
  e$initiator <- factor(kInitiators[e$initiator], levels = kInitiators)
  e$condition <- factor(e$condition, levels = study$conditions)
  p <- ggplot(e, aes(x, z)) + level_layers(s$level) +
    geom_point(aes(colour = initiator), size = 1.2, alpha = 0.7) +
    scale_colour_manual(values = c("took control" = "#d7301f", "handed over control" = "#2171b5")) +
    facet_grid(initiator ~ condition) + coord_fixed() +
    labs(x = "x (u)", y = "z (u)", colour = "the human") + report_theme()
  block_figure(save_figure(p, tmp, "exchange_positions", 6.5),
               "Ball positions where the human took or handed over control, evaluation trials (thesis Figure 3.22)")
}

kLogColumns <- c("t", "f_hip_x", "f_hip_z", "role_x", "role_z")

read_log_columns <- function(path) {
  if (!grepl("[.]csv$", path)) fail_input(path, 0, "--log", "a run's .csv log is needed here (convert a .csv.zst or .h5 first)")
  head <- strsplit(readLines(path, n = 1, warn = FALSE), ",")[[1]]
  missing <- setdiff(kLogColumns, head)
  if (length(missing) > 0) fail_input(path, 1, "", paste0("no column '", missing[1], "' (a run's --log CSV)"))
  cls <- ifelse(head %in% kLogColumns, "numeric", "NULL")
  d <- tryCatch(read.csv(path, colClasses = cls, comment.char = "#"),
                error = function(e) fail_input(path, 0, "--log", paste("unreadable:", conditionMessage(e))))
  d[, kLogColumns]
}

state_spans <- function(t, state) {
  label <- ifelse(state == 1, "S1", ifelse(state == 3, "S3", "S2,4"))
  change <- c(TRUE, label[-1] != label[-length(label)])
  starts <- which(change)
  ends <- c(starts[-1] - 1, length(t))
  data.frame(start = t[starts], end = t[ends], state = label[starts])
}

force_state_figure <- function(path, tmp) {
  d <- read_log_columns(path)
  if (nrow(d) == 0) return(NULL)
  axes <- c("x", "z")
  forces <- do.call(rbind, lapply(axes, function(a) data.frame(t = d$t, force = d[[paste0("f_hip_", a)]], axis = a)))
  spans <- do.call(rbind, lapply(axes, function(a) cbind(state_spans(d$t, d[[paste0("role_", a)]]), axis = a)))
  spans$state <- factor(spans$state, levels = names(kStateColours))
  p <- ggplot() +
    geom_rect(data = spans, aes(xmin = start, xmax = end, ymin = -Inf, ymax = Inf, fill = state), alpha = 0.6) +
    geom_line(data = forces, aes(t, force), colour = "#08306b", linewidth = 0.3) +
    scale_fill_manual(values = kStateColours, drop = FALSE) +
    facet_grid(axis ~ ., labeller = label_both) +
    labs(x = "time (s)", y = "F_HIP (N)", fill = "role state") + report_theme()
  block_figure(save_figure(p, tmp, "force_and_role_state", 4.5),
               paste0("The user's force per axis with the role state shaded, from ", basename(path), " (thesis Figure 3.5)"))
}
