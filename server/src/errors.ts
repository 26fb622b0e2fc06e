// API errors: every error answer is JSON {error: {code, message, problems?}}, never HTML.
import type { FastifyError, FastifyReply, FastifyRequest } from "fastify";

export interface ProblemSummary {
  code: string;
  path: string;
  message: string;
}

export class ApiError extends Error {
  constructor(
    readonly statusCode: number,
    readonly code: string,
    message: string,
    readonly problems?: ProblemSummary[],
    /** Seconds for a Retry-After header (429, 503). */
    readonly retryAfter?: number,
  ) {
    super(message);
  }
}

export function errorBody(error: ApiError) {
  return { error: { code: error.code, message: error.message, ...(error.problems ? { problems: error.problems } : {}) } };
}

/** Maps Fastify's own errors (body limit, content type, …) onto the API's codes and sentences. */
function toApiError(error: FastifyError | ApiError): ApiError {
  if (error instanceof ApiError) return error;
  switch (error.code) {
    case "FST_ERR_CTP_BODY_TOO_LARGE":
      return new ApiError(413, "body-too-large", "The body is larger than the limit of 8 MiB (8,388,608 bytes).");
    case "FST_ERR_CTP_INVALID_MEDIA_TYPE":
      return new ApiError(415, "unsupported-media-type", "Send the body as JSON with the header Content-Type: application/json.");
    case "FST_ERR_CTP_INVALID_CONTENT_LENGTH":
      return new ApiError(400, "bad-content-length", "The Content-Length header does not match the body.");
  }
  const status = error.statusCode ?? 500;
  if (status >= 400 && status < 500) return new ApiError(status, "bad-request", error.message);
  return new ApiError(500, "internal", "The server failed to handle this request; it has been logged.");
}

export function handleError(error: FastifyError | ApiError, request: FastifyRequest, reply: FastifyReply) {
  const apiError = toApiError(error);
  if (apiError.statusCode >= 500) request.log.error(error);
  if (apiError.retryAfter !== undefined) reply.header("retry-after", String(apiError.retryAfter));
  reply.code(apiError.statusCode).type("application/json; charset=utf-8").send(errorBody(apiError));
}
